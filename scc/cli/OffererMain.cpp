// scc-offerer: the RemoteStateOfferer of one group (paper 3.3.7) in its own process. It loads
// the group (its XML and plugin) like scc run does, waits until the components the group's
// StatechartContext names are reachable, and then offers the group's public states over Ice;
// `scc run` starts one per group, IceGrid starts them when deployed (scc deploy).
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <charconv>
#include <cstdlib>
#include <iostream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "scc/cli/GroupPlugins.h"
#include "scc/cli/Session.h"
#include "scc/resolve/Resolver.h"
#include "scc/runtime/ProgramBuilder.h"
#include "scc/runtime/SharedClock.h"
#include "scc/runtime/StateLibrary.h"
#include "scc/runtime/VisitRunner.h"
#include "scc/runtime/ice/IceComponents.h"
#include "scc/runtime/ice/IceConditions.h"
#include "scc/runtime/ice/IceRemoteStates.h"
#include "scc/runtime/ice/IceSetup.h"
#include "scc/runtime/ice/OffererServant.h"
#include "scc/runtime/ice/RunSecret.h"

namespace {

using namespace scc;

struct OffererOptions {
  cli::PackagePathOptions paths;
  std::string group;
  std::string profile = "Root";
  std::vector<std::string> plugins, pluginPaths;
  std::string endpoints = "tcp -h 127.0.0.1 -p 0";
  long componentTimeoutMs = 30000;
};

int usage(const std::string& message) {
  std::cerr << "scc-offerer: " << message << "\n"
            << "usage: scc-offerer --group GROUP [--package-path DIR]... "
               "[--no-default-package-path] [--profile P]\n"
            << "                   [--plugin FILE]... [--plugin-path DIR]... [--endpoints "
               "ICE-ENDPOINTS]\n"
            << "                   [--component-timeout-ms N] [--Ice.Default.Locator=PROXY] "
               "[--Ice.*=...]\n";
  return cli::kExitUsage;
}

bool parse(int argc, char** argv, OffererOptions& o, std::string& error) {
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto value = [&](std::string& out) {
      if (i + 1 >= argc) {
        error = a + " needs a value";
        return false;
      }
      out = argv[++i];
      return true;
    };
    std::string v;
    if (a == "--group") {
      if (!value(o.group)) return false;
    } else if (a == "--package-path") {
      if (!value(v)) return false;
      o.paths.packagePath.push_back(v);
    } else if (a == "--no-default-package-path") {
      o.paths.noDefaultPackagePath = true;
    } else if (a == "--profile") {
      if (!value(o.profile)) return false;
    } else if (a == "--plugin") {
      if (!value(v)) return false;
      o.plugins.push_back(v);
    } else if (a == "--plugin-path") {
      if (!value(v)) return false;
      o.pluginPaths.push_back(v);
    } else if (a == "--endpoints") {
      if (!value(o.endpoints)) return false;
    } else if (a == "--component-timeout-ms") {
      if (!value(v)) return false;
      auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), o.componentTimeoutMs);
      if (ec != std::errc() || end != v.data() + v.size() || o.componentTimeoutMs < 0) {
        error = "--component-timeout-ms needs a whole number of milliseconds, got '" + v + "'";
        return false;
      }
    } else if (a.starts_with("--scc.")) {
      // properties for scc's own use (the launcher's object registry); read by Ice
    } else {
      error = "unknown argument '" + a + "'";
      return false;
    }
  }
  if (o.group.empty()) error = "--group is required";
  return error.empty();
}

int serve(int argc, char** argv, const sigset_t& signals) {
  std::shared_ptr<Ice::Communicator> communicator;
  try {
    communicator = wire::makeCommunicator(argc, argv);
  } catch (const Ice::Exception& e) {
    return usage(std::string("bad Ice arguments: ") + e.what());
  }
  Ice::CommunicatorHolder holder(communicator);
  OffererOptions o;
  std::string error;
  if (!parse(argc, argv, o, error)) return usage(error);
  // Started by scc run --sim-offerers: timeouts run on the simulation's time, as they do there.
  if (const char* fd = std::getenv(runtime::kSharedClockEnv)) {
    if (!runtime::installSharedStatechartClock(fd, error)) {
      std::cerr << "scc-offerer: " << error << '\n';
      return cli::kExitInternal;
    }
  }

  cli::DiagnosticOptions diagnosticOptions;
  cli::Session session(diagnosticOptions);
  session.setUpPackagePath(o.paths, {});
  session.workspace.load();
  const model::Group* group = session.workspace.findGroup(o.group);
  if (group == nullptr) {
    session.finish();
    std::cerr << "scc-offerer: no group '" << o.group << "' on the package path\n";
    return cli::kExitUsage;
  }
  runtime::StateRegistry registry;
  if (!cli::loadGroupPlugins("scc-offerer", o.plugins, o.pluginPaths,
                             resolve::dependencyClosure(session.workspace, {group}), registry)) {
    return cli::kExitUsage;
  }
  runtime::BuildOptions build;
  build.profile = o.profile;
  build.registry = &registry;
  runtime::StateLibrary library(session.workspace, build);

  // The group's components, by the names its configuration gives them.
  runtime::GroupRuntime groupRuntime;
  groupRuntime.name = group->name;
  for (const model::Proxy& p : group->proxies)
    groupRuntime.proxies.push_back(p.value);
  std::vector<std::string> lineage = session.workspace.profiles().lineage(o.profile);
  if (lineage.empty()) lineage = {o.profile};
  groupRuntime.properties = runtime::mergedProperties(*group, {lineage.rbegin(), lineage.rend()});
  wire::IceComponentDirectory components(communicator, wire::componentNames(groupRuntime));
  std::vector<std::string> missing;
  if (!components.waitReachable(std::chrono::milliseconds(o.componentTimeoutMs), missing)) {
    std::cerr << "scc-offerer: group '" << o.group << "' needs components that are not reachable:";
    for (const auto& m : missing)
      std::cerr << ' ' << m;
    std::cerr << '\n';
    return cli::kExitInternal;
  }

  // Every other group runs in its own offerer.
  std::set<std::string> others;
  for (const model::Group* g : resolve::dependencyClosure(session.workspace, {group})) {
    if (g->name != group->name) others.insert(g->name);
  }
  wire::IceRemoteStates remote(communicator, others);
  // Before the runner: its visits remove their conditions when it breaks them.
  std::unique_ptr<wire::RemoteConditionService> conditions;
  runtime::VisitRunner runner(library, &components);
  runner.setRemoteStates(&remote);

  std::vector<std::string> publicStates;
  for (const auto& e : group->states) {
    if (e.state && e.visibility() == model::Visibility::Public)
      publicStates.push_back(e.state->name);
  }
  auto servant = std::make_shared<wire::OffererServant>(group->name, publicStates, runner);
  components.watch(std::chrono::milliseconds(50),
                   [servant, group = o.group](bool up, const std::vector<std::string>& gone) {
                     // Each line is written when it is already true for a caller: entries wait
                     // once "went away" is printed, and "resuming" is printed before they go.
                     if (!up) servant->setSuspended(true);
                     std::cerr << "scc-offerer: group '" << group << "': "
                               << (up ? "its components are back; resuming"
                                      : "a component went away; new entries wait:");
                     for (const auto& m : gone)
                       std::cerr << ' ' << m;
                     std::cerr << '\n';  // std::cerr is unbuffered: out before entries resume
                     if (up) servant->setSuspended(false);
                   });

  // Under IceGrid the node sets Offerer.Endpoints and Offerer.AdapterId; else we do.
  auto props = communicator->getProperties();
  if (props->getProperty("Offerer.Endpoints").empty())
    props->setProperty("Offerer.Endpoints", o.endpoints);
  if (props->getProperty("Offerer.AdapterId").empty() &&
      !props->getProperty("Ice.Default.Locator").empty()) {
    props->setProperty("Offerer.AdapterId", wire::offererName(o.group));
  }
  std::shared_ptr<Ice::ObjectAdapter> adapter;
  try {
    adapter = communicator->createObjectAdapter("Offerer");
    adapter->add(wire::secretChecked(servant), Ice::stringToIdentity(wire::offererName(o.group)));
    // The observers' process (scc run --sim-offerers) takes our states' conditions.
    conditions = std::make_unique<wire::RemoteConditionService>(communicator, adapter);
    runner.setConditionService(conditions.get());
    adapter->activate();  // registers with the locator: callers can reach us from here on
  } catch (const Ice::Exception& e) {
    std::cerr << "scc-offerer: cannot offer group '" << o.group << "': " << e.what() << '\n';
    return cli::kExitInternal;
  }
  // Started on its own (no locator to register with): tell the user where it listens.
  if (props->getProperty("Ice.Default.Locator").empty()) {
    std::cout << "ready "
              << communicator->proxyToString(
                     adapter->createDirectProxy(Ice::stringToIdentity(wire::offererName(o.group))))
              << std::endl;
  }

  // IceGrid stops a server through its Process facet (communicator shutdown) when it has one:
  // that ends the offerer as SIGTERM does.
  std::atomic<bool> ending{false};
  std::thread shutdownWatcher([&communicator, &ending] {
    communicator->waitForShutdown();
    if (!ending) kill(getpid(), SIGTERM);
  });
  int sig = 0;
  sigwait(&signals, &sig);
  ending = true;
  adapter->deactivate();  // unregisters, and takes no more entries
  runner.breakAll();      // the visits' onBreak runs here
  adapter->waitForDeactivate();
  communicator->shutdown();
  shutdownWatcher.join();
  return cli::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  // SIGINT, SIGTERM, SIGHUP and SIGQUIT end the offerer cleanly: one thread waits for them
  // (blocked before any thread starts, so every thread inherits the mask).
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  sigaddset(&signals, SIGHUP);
  sigaddset(&signals, SIGQUIT);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);
  signal(SIGPIPE, SIG_IGN);
  try {
    return serve(argc, argv, signals);
  } catch (const std::exception& e) {
    std::cerr << "scc-offerer: internal error: " << e.what() << '\n';
    return cli::kExitInternal;
  }
}
