#include "scc/launch/TopGroup.h"

#include <filesystem>

#include "scc/check/Validator.h"
#include "scc/launch/GroupPlugins.h"
#include "scc/resolve/Resolver.h"

namespace scc::launch {
namespace fs = std::filesystem;

std::optional<LoadFailure> loadTopGroup(resolve::Workspace& ws, const TopGroupRequest& request,
                                        const std::function<bool()>& printDiagnostics,
                                        TopGroup& out) {
  std::vector<fs::path> extraRoots;
  if (!request.groupFile.empty()) {
    std::error_code ec;
    if (!fs::is_regular_file(request.groupFile, ec))
      return LoadFailure{kExitUsage, "'" + request.groupFile + "' is not a group file"};
    extraRoots.push_back(resolve::packageRootOf(request.groupFile));
  }
  resolve::addPackagePath(ws, request.paths, extraRoots);
  ws.load();
  if (!request.groupFile.empty()) {
    auto found = ws.groupsUnder(request.groupFile);
    if (found.empty()) {
      if (!printDiagnostics()) return LoadFailure{kExitDiagnostics, {}};
      return LoadFailure{kExitUsage, "no group in '" + request.groupFile + "'"};
    }
    out.group = found.front();
  } else {
    out.group = ws.findGroup(request.groupName);
    if (out.group == nullptr) {
      printDiagnostics();
      return LoadFailure{kExitUsage, "no group '" + request.groupName + "' on the package path"};
    }
  }

  if (request.validate) {
    check::ValidateOptions checkOptions;
    checkOptions.profile = request.profile;
    check::validate(ws, {out.group}, checkOptions);
    if (!printDiagnostics()) return LoadFailure{kExitDiagnostics, {}};
  }

  out.closure = resolve::dependencyClosure(ws, {out.group});
  out.registry = std::make_unique<runtime::StateRegistry>();
  if (request.loadPlugins && !loadGroupPlugins(request.who, request.plugins, request.pluginPaths,
                                               out.closure, *out.registry)) {
    return LoadFailure{kExitUsage, {}};  // loadGroupPlugins said why
  }
  out.build.profile = request.profile.value_or("Root");
  out.build.registry = out.registry.get();
  if (request.state) {
    auto program = buildProgram(ws, *out.group, *request.state, out.build);
    if (!program) return LoadFailure{kExitUsage, program.error().message};
    out.program = std::move(*program);
  }
  return std::nullopt;
}

runtime::GroupRuntime groupRuntime(const resolve::Workspace& ws, const model::Group& group,
                                   const std::string& profile) {
  std::vector<std::string> lineage = ws.profiles().lineage(profile);
  if (lineage.empty()) lineage = {profile};
  runtime::GroupRuntime r;
  r.name = group.name;
  for (const model::Proxy& p : group.proxies)
    r.proxies.push_back(p.value);
  r.properties = mergedProperties(group, {lineage.rbegin(), lineage.rend()});
  return r;
}

}  // namespace scc::launch
