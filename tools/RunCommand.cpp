// scc run: validate, load the group plugins, and execute one state as the top-level state.
#include <pthread.h>
#include <signal.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "scc/json/ValueCodec.h"
#include "scc/launch/Breakpoints.h"
#include "scc/launch/DistributedRun.h"
#include "scc/launch/MonitorRun.h"
#include "scc/launch/RunSignals.h"
#include "scc/launch/SimRun.h"
#include "scc/launch/TopGroup.h"
#include "scc/launch/WorkspaceLibrary.h"
#include "scc/resolve/Resolver.h"
#include "scc/runtime/Statechart.h"
#include "scc/runtime/Trace.h"
#include "scc/support/Text.h"
#include "scc/wire/ComponentServer.h"
#include "scc/wire/IceComponents.h"
#include "scc/wire/IceConditions.h"
#include "scc/wire/LocalLocator.h"
#include "scc/wire/RunSecret.h"
#include "tools/Commands.h"
#include "tools/Session.h"

namespace scc::tools {
namespace fs = std::filesystem;
using runtime::RunResult;

namespace {

bool deployedOptions(const RunOptions& options) {
  return options.locator.has_value() || options.iceConfig.has_value();
}

int usageError(const std::string& message) {
  std::cerr << "scc run: " << message << '\n';
  return kExitUsage;
}

const char* outcomeName(RunResult::Outcome o) {
  switch (o) {
    case RunResult::Outcome::Finished:
      return "finished";
    case RunResult::Outcome::Failed:
      return "failed";
    case RunResult::Outcome::TimedOut:
      return "timedOut";
    case RunResult::Outcome::Stopped:
      return "stopped";
  }
  return "stopped";
}

bool parseInputs(const RunOptions& options, const runtime::StateSpec& top,
                 std::vector<std::pair<std::string, runtime::Value>>& out, std::string& error) {
  for (const std::string& arg : options.inputs) {
    std::size_t eq = arg.find('=');
    if (eq == std::string::npos || eq == 0) {
      error = "--input '" + arg + "' is not NAME=JSON";
      return false;
    }
    std::string name = arg.substr(0, eq);
    std::uint32_t slot = top.inputs.find(name);
    if (slot == runtime::kNone) {
      std::vector<std::string> names;
      for (const auto& p : top.inputs.params)
        names.push_back(p.name);
      error = "state '" + top.name + "' has no input '" + name + "'" +
              (names.empty() ? "; it has no inputs" : "; its inputs are " + quotedList(names));
      return false;
    }
    const runtime::ParamSpec& p = top.inputs.params[slot];
    auto value = json::parseAnyValue(arg.substr(eq + 1), p.type);
    if (!value) {
      error =
          "--input " + name + ": not a valid " + p.type.docName() + ": " + value.error().message;
      return false;
    }
    out.emplace_back(name, std::move(*value));
  }
  return true;
}

void printResult(const RunResult& r, const std::string& top) {
  if (r.outcome == RunResult::Outcome::Finished) {
    std::cout << "end state: " << r.endState << '\n';
    std::cout << "event: " << r.event << '\n';
  } else {
    const char* what = r.outcome == RunResult::Outcome::Failed ? "failed"
                       : r.outcome == RunResult::Outcome::TimedOut
                           ? "timed out (its states were broken: onBreak ran)"
                           : "was stopped (its states were broken: onBreak ran)";
    std::cerr << "scc run: " << top << " " << what << ": " << r.reason << '\n';
  }
  for (const auto& [name, value] : r.outputs)
    std::cout << "output " << name << " = " << json::encodePlainValue(value) << '\n';
  std::cout << "duration: " << r.durationMs << " ms\n";
}

// "sim" of the result file: where the robot and the objects ended.
nlohmann::json simJson(const launch::SimEndState& s) {
  auto xyz = [](const launch::SimEndState::Point& p) {
    return nlohmann::json{{"x", p[0]}, {"y", p[1]}, {"z", p[2]}};
  };
  nlohmann::json j;
  j["time"] = s.time;
  if (s.platform)
    j["platform"] = {{"x", (*s.platform)[0]}, {"y", (*s.platform)[1]}, {"yaw", (*s.platform)[2]}};
  j["joints"] = nlohmann::json::object();
  for (const auto& [name, angle] : s.joints)
    j["joints"][name] = angle;
  j["tcps"] = nlohmann::json::object();
  for (const auto& [name, p] : s.tcps)
    j["tcps"][name] = xyz(p);
  j["objects"] = nlohmann::json::object();
  for (const auto& [name, p] : s.objects)
    j["objects"][name] = xyz(p);
  return j;
}

bool writeResult(const std::string& path, const RunResult& r, const std::string& top,
                 const launch::SimRun* sim) {
  nlohmann::json j;
  j["state"] = top;
  j["outcome"] = outcomeName(r.outcome);
  j["endState"] = r.endState;
  j["event"] = r.event;
  if (!r.reason.empty()) j["reason"] = r.reason;
  j["outputs"] = nlohmann::json::object();
  for (const auto& [name, value] : r.outputs)
    j["outputs"][name] = nlohmann::json::parse(json::encodePlainValue(value));
  j["durationMs"] = r.durationMs;
  if (sim != nullptr) j["sim"] = simJson(sim->endState());
  std::ofstream out(path);
  out << j.dump(2) << '\n';
  return static_cast<bool>(out);
}

// Every group but the top state's runs in its own offerer process (DistributedRun.h). With a
// simulated robot and --sim-offerers, this process serves the robot's components over Ice,
// registered with the locator before the first offerer starts (each waits for its components).
std::unique_ptr<launch::DistributedRun> startOfferers(
    const RunOptions& options, const resolve::Workspace& ws, const launch::TopGroup& top,
    launch::SimRun* sim, launch::RunSignals& signals,
    std::unique_ptr<wire::ComponentServer>& simComponents) {
  std::vector<std::string> others;
  for (const model::Group* g : top.closure) {
    if (g != top.group) others.push_back(g->name);
  }
  launch::DistributedRun::BeforeOfferers serve;
  if (sim != nullptr) {
    serve = [&](const std::shared_ptr<Ice::Communicator>& communicator,
                wire::LocalLocator& locator) {
      std::vector<runtime::GroupRuntime> groups;
      for (const model::Group* g : top.closure)
        groups.push_back(launch::groupRuntime(ws, *g, top.build.profile));
      simComponents = std::make_unique<wire::ComponentServer>(communicator, *sim->components(),
                                                              wire::servedComponentNames(groups));
      simComponents->add(wire::makeConditionHandlerServant(sim->conditions()),
                         wire::kConditionHandlerIdentity, "ConditionHandler");
      for (const auto& proxy : simComponents->proxies())
        locator.addObject(proxy);
      std::cout << "sim: components over Ice: " << scc::join(simComponents->served(), ", ") << '\n';
    };
  }
  signals.phase("starting the offerers of " + scc::join(others, ", "));
  std::string error;
  auto distributed = launch::DistributedRun::start(
      options, {resolve::packageRootOf(options.groupFile).string()}, others, error, serve);
  if (!distributed) {
    if (deployedOptions(options))
      std::cerr << "scc run: cannot reach the deployed offerers: " << error << '\n';
    else
      std::cerr << "scc run: cannot start the offerers (use --single-process to run without them): "
                << error << '\n';
  }
  return distributed;
}

// Without a simulated robot, the top state's group finds its components as Ice objects through
// the run's locator, and its states start only once they all answer (as an offerer's do); the
// group is told when one goes away and when it is back. Null and true when it needs none.
bool waitForTopComponents(const RunOptions& options, const runtime::GroupRuntime& topGroup,
                          launch::DistributedRun& distributed, launch::RunSignals& signals,
                          std::unique_ptr<wire::IceComponentDirectory>& out) {
  auto names = wire::componentNames(topGroup);
  if (names.empty()) return true;
  out = std::make_unique<wire::IceComponentDirectory>(distributed.communicator(), names);
  std::cerr << "scc run: group '" << topGroup.name << "': waiting for its components\n";
  std::vector<std::string> wanted;
  for (const auto& name : names)
    wanted.push_back(name.second);
  signals.phase("waiting for the components of group '" + topGroup.name +
                "': " + scc::join(wanted, ", "));
  std::vector<std::string> missing;
  if (!out->waitReachable(std::chrono::milliseconds(options.componentTimeoutMs), missing)) {
    std::cerr << "scc run: group '" << topGroup.name << "': components not reachable after "
              << options.componentTimeoutMs << " ms: " << scc::join(missing, ", ")
              << " (start them, or check the locator)\n";
    return false;
  }
  out->watch(std::chrono::milliseconds(50),
             [name = topGroup.name](bool all, const std::vector<std::string>& gone) {
               if (all) {
                 std::cerr << "scc run: group '" << name << "': its components are back\n";
               } else {
                 std::cerr << "scc run: group '" << name
                           << "': a component went away: " << scc::join(gone, ", ") << '\n';
               }
             });
  return true;
}

// The simulated robot's checks that need the other options.
std::optional<std::string> simOfferersError(const RunOptions& options, launch::SimRun* sim) {
  if (!options.simOfferers) return std::nullopt;
  if (sim == nullptr) return "--sim-offerers needs a simulated robot (--scene or --robot)";
  if (options.singleProcess || deployedOptions(options))
    return "--sim-offerers starts the offerers itself; it does not go with --single-process, "
           "--locator or --ice-config";
  return std::nullopt;
}

// --monitor: the live view, on the address given (127.0.0.1 unless it names a host).
std::unique_ptr<launch::MonitorRun> startMonitor(const RunOptions& options,
                                                 const resolve::Workspace& ws,
                                                 const model::Group& group,
                                                 launch::Breakpoints* breaks, std::string& error) {
  auto where = launch::parseListenAddress(*options.monitor, error);
  if (!where) {
    error = "--monitor " + error;
    return nullptr;
  }
  const model::StateEntry* entry = group.findStateByName(options.state);
  if (entry == nullptr || !entry->state) {
    error = "--monitor: no state '" + options.state + "' in group '" + group.name + "'";
    return nullptr;
  }
  auto monitor = launch::MonitorRun::start(ws, group, *entry->state, *where, breaks, error);
  if (!monitor) {
    error = "--monitor: " + error;
    return nullptr;
  }
  if (!launch::isLoopback(where->host)) {
    std::cerr << "scc run: the monitor listens on " << where->host
              << ", not only on this machine: anyone who reaches it sees the run's values\n";
  }
  std::cerr << "scc run: monitor at " << monitor->url() << '\n';
  return monitor;
}

// Where a paused run says so, and how it goes on again.
void listenToBreakpoints(launch::Breakpoints& breaks, launch::RunSignals& signals,
                         launch::MonitorRun* monitor, launch::SimRun* sim) {
  launch::Breakpoints::Listener listener;
  if (sim != nullptr) {
    listener.time = [sim](bool stand) {
      if (stand)
        sim->pause();
      else
        sim->resume();
    };
  }
  listener.paused = [monitor](const std::string& path, const std::string& inputs) {
    std::cerr << "scc run: paused before entering " << path << ", inputs " << inputs
              << "; Enter goes on, s and Enter steps to the next state" << std::endl;
    if (monitor != nullptr) {
      auto where = nlohmann::json::parse(inputs, nullptr, false);
      monitor->feed().setPaused(nlohmann::json{
          {"state", path},
          {"inputs", where.is_discarded()
                         ? nlohmann::json()
                         : where}}.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace));
    }
  };
  listener.resumed = [monitor] {
    if (monitor != nullptr) monitor->feed().setPaused("");
    std::cerr << "scc run: going on" << std::endl;
  };
  breaks.setListener(std::move(listener));
  signals.setPausedFor([&breaks] { return breaks.pausedFor(); });
}

// The terminal's side of --break: a line goes on, "s" steps. Detached: it ends with the process
// (a read of the terminal cannot be interrupted otherwise).
void readBreakCommands(launch::Breakpoints& breaks) {
  std::thread([&breaks] {
    std::string line;
    while (std::getline(std::cin, line)) {
      if (line == "s" || line == "step")
        breaks.step();
      else
        breaks.resume();
    }
  }).detach();
}

}  // namespace

int runRun(const RunOptions& options) {
  // The offerers and components this run starts answer only its own processes (RunSecret.h);
  // deployed offerers are reached as the deployment allows. Before any thread exists (setenv).
  if (!deployedOptions(options) && wire::runSecret().empty()) {
    std::string why;
    if (!wire::createRunSecret(why)) {
      std::cerr << "scc run: cannot make the run's secret: " << why << '\n';
      return kExitInternal;
    }
  }
  // Every phase answers SIGINT, SIGTERM, SIGHUP and SIGQUIT (RunSignals.h). Constructed
  // first, before any thread exists, so that every later thread inherits the blocked signals.
  launch::RunSignals signals;

  if (options.singleProcess && deployedOptions(options))
    return usageError(
        "--single-process runs no offerers; it does not go with --locator or --ice-config");
  Session session(options.diagnostics);
  launch::TopGroupRequest request{.who = "scc run",
                                  .groupFile = options.groupFile,
                                  .paths = options.paths,
                                  .profile = options.profile,
                                  .plugins = options.plugins,
                                  .pluginPaths = options.pluginPaths,
                                  .state = options.state};
  launch::TopGroup top;
  if (auto failure = launch::loadTopGroup(
          session.workspace, request, [&] { return session.finish() == kExitOk; }, top)) {
    return failure->message.empty() ? failure->status : usageError(failure->message);
  }
  const runtime::Program& program = *top.program;

  std::vector<std::pair<std::string, runtime::Value>> inputs;
  std::string error;
  if (!parseInputs(options, *program.top(), inputs, error)) return usageError(error);

  std::unique_ptr<runtime::Trace> trace;
  if (options.trace) {
    signals.phase("opening the trace '" + *options.trace + "'");
    trace = std::make_unique<runtime::Trace>(*options.trace, program);
    if (!trace->ok()) return usageError("cannot write the trace to '" + *options.trace + "'");
  }
  // Breakpoints stop the statechart clock; a simulated robot's clock is the simulation's, which
  // then stands still itself (listenToBreakpoints).
  const bool simulated = options.scene || options.robot || options.scenario;
  std::unique_ptr<launch::Breakpoints> breaks;
  if (!options.breaks.empty() || options.monitor) {
    breaks = std::make_unique<launch::Breakpoints>(
        launch::splitBreakStates(options.breaks),
        simulated ? launch::Breakpoints::Time::External : launch::Breakpoints::Time::Wall);
  }
  std::unique_ptr<launch::MonitorRun> monitor;
  if (options.monitor) {
    monitor = startMonitor(options, session.workspace, *top.group, breaks.get(), error);
    if (!monitor) return usageError(error);
    if (!trace) trace = std::make_unique<runtime::Trace>(program);
    trace->setTap(&monitor->tap());
  }

  // A simulated robot's components live in this process, so its groups do too (SimRun.h).
  std::unique_ptr<launch::SimRun> sim = launch::SimRun::start(options, error);
  if (!error.empty()) return usageError(error);
  if (auto why = simOfferersError(options, sim.get())) return usageError(*why);
  if (options.simOfferers && !sim->shareClock(error)) {
    std::cerr << "scc run: cannot share the simulated time with the offerers: " << error << '\n';
    return kExitInternal;
  }
  // The page shows the simulated robot's installed conditions; this goes before the handler.
  std::unique_ptr<launch::MonitorRun::ShownConditions> shownConditions;
  if (monitor && sim) shownConditions = monitor->showConditions(sim->conditionHandler());

  // DynamicRemoteStates compile their targets on demand from the same workspace and plugins.
  launch::WorkspaceLibrary library(session.workspace, top.build);
  std::unique_ptr<launch::DistributedRun> distributed;
  std::unique_ptr<wire::ComponentServer> simComponents;  // goes before the simulation
  if (!options.singleProcess && (!sim || options.simOfferers) &&
      (top.closure.size() > 1 || deployedOptions(options))) {
    distributed = startOfferers(options, session.workspace, top, sim.get(), signals, simComponents);
    if (!distributed) return kExitInternal;
  }
  std::unique_ptr<wire::IceComponentDirectory> topComponents;
  if (distributed && !sim &&
      !waitForTopComponents(options, *program.top()->group, *distributed, signals, topComponents)) {
    return kExitInternal;
  }

  runtime::Statechart chart(top.program, sim ? sim->components() : topComponents.get());
  if (sim) sim->attach(chart);
  chart.setTrace(trace.get());
  if (breaks) {
    listenToBreakpoints(*breaks, signals, monitor.get(), sim.get());
    chart.setEntryHook(breaks.get());
    if (!options.breaks.empty()) readBreakCommands(*breaks);
  }
  chart.setStateLibrary(&library);
  if (distributed) chart.setRemoteStates(&distributed->remoteStates());
  if (monitor && options.monitorWait) {
    signals.phase("waiting for a page at " + monitor->url());
    if (!monitor->waitForPage(std::chrono::seconds(60)))
      std::cerr << "scc run: no page came to " << monitor->url() << " in 60 s; the chart starts\n";
  }
  // The timeout runs on the same thread as the signals, from before the start: a chart that
  // loops from onEnter may never return from start() on this thread.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  if (options.timeoutMs) deadline = launch::deadlineAfter(*options.timeoutMs);
  signals.watch(chart, deadline);
  chart.start(inputs);
  RunResult result = chart.wait();
  signals.release();
  if (monitor) monitor->finish(result);
  if (distributed) distributed->stop();  // no offerer outlives the run
  if (sim) sim->stop();  // the robot's final state is the one at the end of the chart

  const std::string& name = program.top()->name;
  printResult(result, name);
  if (sim) sim->report(std::cout);
  if (options.result) signals.phase("writing the result to '" + *options.result + "'");
  if (options.result && !writeResult(*options.result, result, name, sim.get())) {
    std::cerr << "scc run: cannot write the result to '" << *options.result << "'\n";
    return kExitInternal;
  }
  return result.ok() && result.event != "Failure" ? kExitOk : kExitRunFailed;
}

}  // namespace scc::tools
