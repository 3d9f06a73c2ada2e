// scc monitor TRACE GROUPFILE [STATE]: the page of scc run --monitor, replaying a finished run's
// trace (scc run --trace) at any speed; the chart comes from the group, as in the run.
#include <signal.h>

#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "scc/launch/MonitorRun.h"
#include "scc/launch/TopGroup.h"
#include "scc/monitor/ChartJson.h"
#include "scc/monitor/MonitorServer.h"
#include "scc/support/Files.h"
#include "tools/Commands.h"
#include "tools/Session.h"

namespace scc::tools {

namespace {

int usageError(const std::string& message) {
  std::cerr << "scc monitor: " << message << '\n';
  return kExitUsage;
}

// Every line a JSON object; the state of the first state.entered is the run's top state.
bool readTrace(const std::string& path, const std::string& text, std::string& topState,
               std::string& error) {
  std::istringstream in(text);
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    auto j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("kind") || !j["kind"].is_string()) {
      error = path + ":" + std::to_string(number) +
              ": not a record of a scc run trace (one JSON object per line, from scc run --trace)";
      return false;
    }
    if (topState.empty() && j["kind"] == "state.entered" && j.contains("state") &&
        j["state"].is_string())
      topState = j["state"].get<std::string>();
  }
  if (topState.empty()) {
    error = path + ": the trace enters no state (is it the trace of a run that started?)";
    return false;
  }
  return true;
}

}  // namespace

int runMonitor(const MonitorOptions& options) {
  std::string error;
  auto where = launch::parseListenAddress(options.listen, error);
  if (!where) return usageError("--listen " + error);
  auto text = readFile(options.trace, error);
  if (!text) return usageError("cannot read the trace '" + options.trace + "': " + error);
  std::string traced;
  if (!readTrace(options.trace, *text, traced, error)) return usageError(error);
  std::string stateName = options.state.value_or(traced.substr(0, traced.find('/')));

  // The group as scc run loads it (package path, checks), without its plugins.
  Session session(options.diagnostics);
  launch::TopGroupRequest request{.who = "scc monitor",
                                  .groupFile = options.groupFile,
                                  .paths = options.paths,
                                  .loadPlugins = false};
  launch::TopGroup loaded;
  if (auto failure = launch::loadTopGroup(
          session.workspace, request, [&] { return session.finish() == kExitOk; }, loaded)) {
    return failure->message.empty() ? failure->status : usageError(failure->message);
  }
  const model::Group* group = loaded.group;
  const model::StateEntry* entry = group->findStateByName(stateName);
  if (entry == nullptr || !entry->state) {
    return usageError("group '" + group->name + "' has no state '" + stateName +
                      "' (the trace's top state); name the state after the group file");
  }

  monitor::ServerOptions server;
  server.host = where->host;
  server.port = where->port;
  server.chart = monitor::chartJson(session.workspace, *group, *entry->state, "replay");
  server.trace = std::move(*text);
  // Blocked before the server's threads start, so that they inherit it: sigwait() below gets
  // the signal, and the server stops cleanly.
  sigset_t set;
  sigemptyset(&set);
  for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT})
    sigaddset(&set, s);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  auto running = monitor::MonitorServer::start(std::move(server), error);
  if (!running) return usageError(error);
  if (!launch::isLoopback(where->host)) {
    std::cerr << "scc monitor: listening on " << where->host
              << ", not only on this machine: anyone who reaches it sees the trace\n";
  }
  std::cerr << "scc monitor: replaying " << options.trace << " at " << running->url()
            << " (Ctrl-C ends)\n";
  // Until a signal: the page plays the trace by itself.
  int got = 0;
  sigwait(&set, &got);
  running->stop();
  return kExitOk;
}

}  // namespace scc::tools
