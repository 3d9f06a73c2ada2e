// scc-offerer: the RemoteStateOfferer of one group in its own process (scc-offerer(1)). This
// file is the program: its options, its signals, and the loading of its group; the serving is
// scc/launch/Offerer.cpp. `scc run` starts one per group, IceGrid starts them when deployed.
#include <pthread.h>
#include <signal.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

#include "scc/launch/Offerer.h"
#include "scc/runtime/SharedClock.h"
#include "scc/wire/IceSetup.h"
#include "tools/Session.h"

namespace {

using namespace scc;

struct OffererOptions {
  tools::PackagePathOptions paths;
  std::string group;
  std::string profile = "Root";
  std::vector<std::string> plugins, pluginPaths;
  launch::OffererConfig config;
};

// What is left of the command line once Ice took its --Ice.* properties. --scc.* properties
// are for scc's own use (the launcher's object registry) and are read through Ice.
int parse(int argc, char** argv, OffererOptions& o) {
  CLI::App app{"scc-offerer - the RemoteStateOfferer of one statechart group (scc-offerer(1))",
               "scc-offerer"};
  app.add_option("--group", o.group, "The group whose public states are offered")
      ->required()
      ->type_name("GROUP");
  app.add_option("--package-path", o.paths.packagePath,
                 "Folder searched for statechart groups; repeatable")
      ->type_name("DIR")
      ->allow_extra_args(false);
  app.add_flag("--no-default-package-path", o.paths.noDefaultPackagePath,
               "Do not search the packages scc ships");
  app.add_option("--profile", o.profile, "Profile for defaults and configuration")
      ->type_name("PROFILE");
  app.add_option("--plugin", o.plugins, "Load this group plugin; repeatable")
      ->type_name("FILE")
      ->allow_extra_args(false);
  app.add_option("--plugin-path", o.pluginPaths, "Folder searched for group plugins; repeatable")
      ->type_name("DIR")
      ->allow_extra_args(false);
  app.add_option("--endpoints", o.config.endpoints,
                 "Where to listen when neither IceGrid nor a locator says (Ice endpoints)")
      ->type_name("ICE-ENDPOINTS");
  app.add_option("--component-timeout-ms", o.config.componentTimeoutMs,
                 "How long to wait for the group's components")
      ->type_name("N")
      ->check(CLI::NonNegativeNumber);
  std::vector<std::string> args;
  for (int i = argc - 1; i > 0; --i) {
    std::string a = argv[i];
    if (!a.starts_with("--scc.")) args.push_back(a);
  }
  try {
    app.parse(args);
  } catch (const CLI::ParseError& e) {
    int status = app.exit(e);
    return status == 0 ? -1 : kExitUsage;  // -1: help was printed, exit 0
  }
  return kExitOk;
}

int serve(int argc, char** argv, const sigset_t& signals) {
  std::shared_ptr<Ice::Communicator> communicator;
  try {
    communicator = wire::makeCommunicator(argc, argv);
  } catch (const Ice::Exception& e) {
    std::cerr << "scc-offerer: bad Ice arguments: " << e.what() << '\n';
    return kExitUsage;
  }
  Ice::CommunicatorHolder holder(communicator);
  OffererOptions o;
  if (int status = parse(argc, argv, o); status != kExitOk) return status < 0 ? kExitOk : status;
  // Started by scc run --sim-offerers: timeouts run on the simulation's time, as they do there.
  if (const char* fd = std::getenv(runtime::kSharedClockEnv)) {
    std::string error;
    if (!runtime::installSharedStatechartClock(fd, error)) {
      std::cerr << "scc-offerer: " << error << '\n';
      return kExitInternal;
    }
  }

  tools::DiagnosticOptions diagnosticOptions;
  tools::Session session(diagnosticOptions);
  launch::TopGroupRequest request{.who = "scc-offerer",
                                  .groupName = o.group,
                                  .paths = o.paths,
                                  .profile = o.profile,
                                  .validate = false,  // scc run validated the whole chart
                                  .plugins = o.plugins,
                                  .pluginPaths = o.pluginPaths};
  launch::TopGroup top;
  if (auto failure = launch::loadTopGroup(
          session.workspace, request, [&] { return session.finish() == kExitOk; }, top)) {
    if (!failure->message.empty()) std::cerr << "scc-offerer: " << failure->message << '\n';
    return failure->status;
  }
  return launch::serveOfferer(communicator, session.workspace, top, o.config, signals);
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
    return kExitInternal;
  }
}
