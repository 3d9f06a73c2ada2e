#include "scc/launch/Offerer.h"

#include <pthread.h>
#include <unistd.h>

#include <atomic>
#include <iostream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "scc/launch/WorkspaceLibrary.h"
#include "scc/runtime/VisitRunner.h"
#include "scc/wire/IceComponents.h"
#include "scc/wire/IceConditions.h"
#include "scc/wire/IceRemoteStates.h"
#include "scc/wire/IceSetup.h"
#include "scc/wire/OffererServant.h"
#include "scc/wire/RunSecret.h"

namespace scc::launch {

ExitStatus serveOfferer(const std::shared_ptr<Ice::Communicator>& communicator,
                        const resolve::Workspace& ws, const TopGroup& top,
                        const OffererConfig& config, const sigset_t& signals) {
  // The group's components, by the names its configuration gives them.
  const model::Group* group = top.group;
  WorkspaceLibrary library(ws, top.build);
  wire::IceComponentDirectory components(
      communicator, wire::componentNames(groupRuntime(ws, *group, top.build.profile)));
  std::vector<std::string> missing;
  if (!components.waitReachable(std::chrono::milliseconds(config.componentTimeoutMs), missing)) {
    std::cerr << "scc-offerer: group '" << group->name
              << "' needs components that are not reachable:";
    for (const auto& m : missing)
      std::cerr << ' ' << m;
    std::cerr << '\n';
    return kExitInternal;
  }

  // Every other group runs in its own offerer.
  std::set<std::string> others;
  for (const model::Group* g : top.closure) {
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
                   [servant, name = group->name](bool up, const std::vector<std::string>& gone) {
                     // Each line is written when it is already true for a caller: entries wait
                     // once "went away" is printed, and "resuming" is printed before they go.
                     if (!up) servant->setSuspended(true);
                     std::cerr << "scc-offerer: group '" << name << "': "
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
    props->setProperty("Offerer.Endpoints", config.endpoints);
  if (props->getProperty("Offerer.AdapterId").empty() &&
      !props->getProperty("Ice.Default.Locator").empty()) {
    props->setProperty("Offerer.AdapterId", wire::offererName(group->name));
  }
  std::shared_ptr<Ice::ObjectAdapter> adapter;
  try {
    adapter = communicator->createObjectAdapter("Offerer");
    adapter->add(wire::secretChecked(servant),
                 Ice::stringToIdentity(wire::offererName(group->name)));
    // The observers' process (scc run --sim-offerers) takes our states' conditions.
    conditions = std::make_unique<wire::RemoteConditionService>(communicator, adapter);
    runner.setConditionService(conditions.get());
    adapter->activate();  // registers with the locator: callers can reach us from here on
  } catch (const Ice::Exception& e) {
    std::cerr << "scc-offerer: cannot offer group '" << group->name << "': " << e.what() << '\n';
    return kExitInternal;
  }
  // Started on its own (no locator to register with): tell the user where it listens.
  if (props->getProperty("Ice.Default.Locator").empty()) {
    std::cout << "ready "
              << communicator->proxyToString(adapter->createDirectProxy(
                     Ice::stringToIdentity(wire::offererName(group->name))))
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
  return kExitOk;
}

}  // namespace scc::launch
