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

#include "scc/check/Validator.h"
#include "scc/cli/Commands.h"
#include "scc/cli/DistributedRun.h"
#include "scc/cli/GroupPlugins.h"
#include "scc/cli/RunSignals.h"
#include "scc/cli/Session.h"
#include "scc/cli/SimRun.h"
#include "scc/io/ValueCodec.h"
#include "scc/resolve/Resolver.h"
#include "scc/runtime/PluginLoader.h"
#include "scc/runtime/ProgramBuilder.h"
#include "scc/runtime/StateLibrary.h"
#include "scc/runtime/Statechart.h"
#include "scc/runtime/Trace.h"
#include "scc/runtime/ice/ComponentServer.h"
#include "scc/runtime/ice/IceComponents.h"
#include "scc/runtime/ice/IceConditions.h"
#include "scc/runtime/ice/LocalLocator.h"
#include "scc/runtime/ice/RunSecret.h"
#include "scc/support/Text.h"

namespace scc::cli {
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

// Loads --plugin files, then the plugin of every group the top state reaches.
bool loadPlugins(const RunOptions& options, const std::vector<const model::Group*>& groups,
                 runtime::StateRegistry& registry) {
  return loadGroupPlugins("scc run", options.plugins, options.pluginPaths, groups, registry);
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
    auto value = io::parseAnyValue(arg.substr(eq + 1), p.type);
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
    std::cout << "output " << name << " = " << io::encodePlainValue(value) << '\n';
  std::cout << "duration: " << r.durationMs << " ms\n";
}

bool writeResult(const std::string& path, const RunResult& r, const std::string& top) {
  nlohmann::json j;
  j["state"] = top;
  j["outcome"] = outcomeName(r.outcome);
  j["endState"] = r.endState;
  j["event"] = r.event;
  if (!r.reason.empty()) j["reason"] = r.reason;
  j["outputs"] = nlohmann::json::object();
  for (const auto& [name, value] : r.outputs)
    j["outputs"][name] = nlohmann::json::parse(io::encodePlainValue(value));
  j["durationMs"] = r.durationMs;
  std::ofstream out(path);
  out << j.dump(2) << '\n';
  return static_cast<bool>(out);
}

// The closure's groups as their offerers see them (name, Proxies, configuration for the
// profile), for the names under which the simulated robot's components are served.
std::vector<runtime::GroupRuntime> groupRuntimes(const resolve::Workspace& workspace,
                                                 const std::vector<const model::Group*>& groups,
                                                 const std::string& profile) {
  std::vector<std::string> lineage = workspace.profiles().lineage(profile);
  if (lineage.empty()) lineage = {profile};
  std::vector<runtime::GroupRuntime> out;
  for (const model::Group* g : groups) {
    runtime::GroupRuntime r;
    r.name = g->name;
    for (const model::Proxy& p : g->proxies)
      r.proxies.push_back(p.value);
    r.properties = runtime::mergedProperties(*g, {lineage.rbegin(), lineage.rend()});
    out.push_back(std::move(r));
  }
  return out;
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
  RunSignals signals;

  if (options.singleProcess && (options.locator || options.iceConfig))
    return usageError(
        "--single-process runs no offerers; it does not go with --locator or --ice-config");
  Session session(options.diagnostics);
  std::error_code ec;
  if (!fs::is_regular_file(options.groupFile, ec))
    return usageError("'" + options.groupFile + "' is not a group file");
  session.setUpPackagePath(options.paths, {resolve::packageRootOf(options.groupFile)});
  session.workspace.load();
  auto found = session.workspace.groupsUnder(options.groupFile);
  if (found.empty())
    return session.finish() == kExitOk ? usageError("no group in '" + options.groupFile + "'")
                                       : kExitDiagnostics;
  const model::Group& group = *found.front();

  check::ValidateOptions checkOptions;
  checkOptions.profile = options.profile;
  check::validate(session.workspace, {&group}, checkOptions);
  if (session.finish() != kExitOk) return kExitDiagnostics;

  runtime::StateRegistry registry;
  std::vector<const model::Group*> closure =
      resolve::dependencyClosure(session.workspace, {&group});
  if (!loadPlugins(options, closure, registry)) return kExitUsage;

  runtime::BuildOptions build;
  build.profile = options.profile.value_or("Root");
  build.registry = &registry;
  auto program = runtime::buildProgram(session.workspace, group, options.state, build);
  if (!program) return usageError(program.error().message);

  std::vector<std::pair<std::string, runtime::Value>> inputs;
  std::string error;
  if (!parseInputs(options, *(*program)->top(), inputs, error)) return usageError(error);

  std::unique_ptr<runtime::Trace> trace;
  if (options.trace) {
    signals.phase("opening the trace '" + *options.trace + "'");
    trace = std::make_unique<runtime::Trace>(*options.trace, **program);
    if (!trace->ok()) return usageError("cannot write the trace to '" + *options.trace + "'");
  }

  // A simulated robot's components live in this process, so its groups do too (SimRun.h).
  std::unique_ptr<SimRun> sim = SimRun::start(options, error);
  if (!error.empty()) return usageError(error);
  if (options.simOfferers) {
    if (!sim) return usageError("--sim-offerers needs a simulated robot (--scene or --robot)");
    if (options.singleProcess || deployedOptions(options))
      return usageError(
          "--sim-offerers starts the offerers itself; it does not go with --single-process, "
          "--locator or --ice-config");
    if (!sim->shareClock(error)) {
      std::cerr << "scc run: cannot share the simulated time with the offerers: " << error << '\n';
      return kExitInternal;
    }
  }

  // DynamicRemoteStates compile their targets on demand from the same workspace and plugins.
  runtime::StateLibrary library(session.workspace, build);
  // Every group but the top state's runs in its own offerer process, unless --single-process.
  std::unique_ptr<DistributedRun> distributed;
  // A simulated robot's groups run here too, unless --sim-offerers: then this process serves
  // the robot's components over Ice (registered with the launcher's locator before the first
  // offerer starts, as each offerer waits for its components).
  const bool deployed = deployedOptions(options);
  std::unique_ptr<wire::ComponentServer> simComponents;  // goes before the simulation
  if (!options.singleProcess && (!sim || options.simOfferers) && (closure.size() > 1 || deployed)) {
    std::vector<std::string> others;
    for (const model::Group* g : closure) {
      if (g != &group) others.push_back(g->name);
    }
    DistributedRun::BeforeOfferers serve;
    if (sim) {
      serve = [&](const std::shared_ptr<Ice::Communicator>& communicator,
                  wire::LocalLocator& locator) {
        simComponents = std::make_unique<wire::ComponentServer>(
            communicator, *sim->components(),
            wire::servedComponentNames(groupRuntimes(session.workspace, closure, build.profile)));
        simComponents->add(wire::makeConditionHandlerServant(sim->conditions()),
                           wire::kConditionHandlerIdentity, "ConditionHandler");
        for (const auto& proxy : simComponents->proxies())
          locator.addObject(proxy);
        std::cout << "sim: components over Ice: " << scc::join(simComponents->served(), ", ")
                  << '\n';
      };
    }
    signals.phase("starting the offerers of " + scc::join(others, ", "));
    distributed = DistributedRun::start(
        options, {resolve::packageRootOf(options.groupFile).string()}, others, error, serve);
    if (!distributed) {
      if (options.locator || options.iceConfig)
        std::cerr << "scc run: cannot reach the deployed offerers: " << error << '\n';
      else
        std::cerr
            << "scc run: cannot start the offerers (use --single-process to run without them): "
            << error << '\n';
      return kExitInternal;
    }
  }

  // The top state's group runs here: without a simulated robot, its components are Ice objects
  // found through the same locator, and its states start only once they all answer (as an
  // offerer's do); the group is told when one goes away and when it is back.
  std::unique_ptr<wire::IceComponentDirectory> topComponents;
  if (distributed && !sim) {
    const runtime::GroupRuntime& topGroup = *(*program)->top()->group;
    auto names = wire::componentNames(topGroup);
    if (!names.empty()) {
      topComponents =
          std::make_unique<wire::IceComponentDirectory>(distributed->communicator(), names);
      std::vector<std::string> missing;
      std::cerr << "scc run: group '" << topGroup.name << "': waiting for its components\n";
      std::vector<std::string> wanted;
      for (const auto& name : names)
        wanted.push_back(name.second);
      signals.phase("waiting for the components of group '" + topGroup.name +
                    "': " + scc::join(wanted, ", "));
      if (!topComponents->waitReachable(std::chrono::milliseconds(options.componentTimeoutMs),
                                        missing)) {
        std::cerr << "scc run: group '" << topGroup.name << "': components not reachable after "
                  << options.componentTimeoutMs << " ms: " << scc::join(missing, ", ")
                  << " (start them, or check the locator)\n";
        return kExitInternal;
      }
      topComponents->watch(
          std::chrono::milliseconds(50),
          [name = topGroup.name](bool all, const std::vector<std::string>& gone) {
            if (all) {
              std::cerr << "scc run: group '" << name << "': its components are back\n";
            } else {
              std::cerr << "scc run: group '" << name
                        << "': a component went away: " << scc::join(gone, ", ") << '\n';
            }
          });
    }
  }

  runtime::Statechart chart(*program, sim ? sim->components() : topComponents.get());
  if (sim) sim->attach(chart);
  chart.setTrace(trace.get());
  chart.setStateLibrary(&library);
  if (distributed) chart.setRemoteStates(&distributed->remoteStates());
  // The timeout runs on the same thread as the signals, from before the start: a chart that
  // loops from onEnter may never return from start() on this thread.
  std::optional<std::chrono::steady_clock::time_point> deadline;
  if (options.timeoutMs) deadline = deadlineAfter(*options.timeoutMs);
  signals.watch(chart, deadline);
  chart.start(inputs);
  RunResult result = chart.wait();
  signals.release();
  if (distributed) distributed->stop();  // no offerer outlives the run
  if (sim) sim->stop();  // the robot's final state is the one at the end of the chart

  const std::string& top = (*program)->top()->name;
  printResult(result, top);
  if (sim) sim->report(std::cout);
  if (options.result) signals.phase("writing the result to '" + *options.result + "'");
  if (options.result && !writeResult(*options.result, result, top)) {
    std::cerr << "scc run: cannot write the result to '" << *options.result << "'\n";
    return kExitInternal;
  }
  return result.ok() && result.event != "Failure" ? kExitOk : kExitRunFailed;
}

}  // namespace scc::cli
