#pragma once
// What scc run, scc deploy and scc-offerer each load before they start: the group (from its
// file or by name on the package path), its checks, the plugins of every group it reaches, and
// the program of the state to run. One function, so that the three cannot drift apart.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scc/launch/ProgramBuilder.h"
#include "scc/resolve/PackagePath.h"
#include "scc/runtime/Program.h"
#include "scc/runtime/StateRegistry.h"
#include "scc/support/ExitStatus.h"

namespace scc::launch {

struct TopGroupRequest {
  std::string who;        // "scc run": the prefix of plugin messages
  std::string groupFile;  // the group's file (scc run, scc deploy), or
  std::string groupName;  // its name on the package path (scc-offerer)
  resolve::PackagePathOptions paths;
  std::optional<std::string> profile;  // checks and program for this profile (default: Root)
  bool validate = true;                // scc validate's checks first, as the run needs them
  bool loadPlugins = true;
  std::vector<std::string> plugins;      // --plugin FILE
  std::vector<std::string> pluginPaths;  // --plugin-path DIR
  std::optional<std::string> state;      // build this state's program
};

struct TopGroup {
  const model::Group* group = nullptr;
  std::vector<const model::Group*> closure;  // every group it reaches, itself included
  std::unique_ptr<runtime::StateRegistry> registry;
  BuildOptions build;                         // profile and registry, for more programs
  std::shared_ptr<runtime::Program> program;  // the program of `state`, when one was asked
};

// Why loading stopped: the exit status, and a message for the user (empty when the
// diagnostics already say it).
struct LoadFailure {
  ExitStatus status = kExitUsage;
  std::string message;
};

// Loads into `ws` (its package path is set up here). `printDiagnostics` is called once, after
// the checks (or when there is no group), and returns whether the diagnostics had errors.
std::optional<LoadFailure> loadTopGroup(resolve::Workspace& ws, const TopGroupRequest& request,
                                        const std::function<bool()>& printDiagnostics,
                                        TopGroup& out);

// A group as its offerer sees it: its name, its Proxies and its configuration for `profile`
// (where its components' names come from).
runtime::GroupRuntime groupRuntime(const resolve::Workspace& ws, const model::Group& group,
                                   const std::string& profile);

}  // namespace scc::launch
