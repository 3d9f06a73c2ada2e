// scc deploy: the IceGrid application descriptor for the offerers of a statechart's groups
// (DeployDescriptor.h), placed on the hosts the user names. `scc run --locator` then runs the
// chart with those offerers instead of starting its own.

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>

#include "scc/launch/DeployDescriptor.h"
#include "scc/launch/TopGroup.h"
#include "scc/resolve/Resolver.h"
#include "scc/support/Files.h"
#include "scc/support/Text.h"
#include "tools/Commands.h"
#include "tools/Session.h"

namespace scc::tools {
namespace fs = std::filesystem;

namespace {

int usageError(const std::string& message) {
  std::cerr << "scc deploy: " << message << '\n';
  return kExitUsage;
}

// IceGrid node names and host addresses go into identities and endpoint strings: letters,
// digits and . _ - (and : for IPv6 addresses) only, so that nothing can be injected there.
bool plainName(const std::string& s, bool address) {
  if (s.empty()) return false;
  for (char c : s) {
    bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
              c == '.' || c == '_' || c == '-' || (address && c == ':');
    if (!ok) return false;
  }
  return true;
}

bool splitPair(const std::string& arg, const char* option, const char* what, std::string& key,
               std::string& value, std::string& error) {
  std::size_t eq = arg.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size()) {
    error = std::string(option) + " '" + arg + "' is not " + what;
    return false;
  }
  key = arg.substr(0, eq);
  value = arg.substr(eq + 1);
  return true;
}

// scc-offerer next to this scc (build tree and installation alike).
std::string defaultOfferer() {
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return (self.parent_path() / "scc-offerer").string();
}

std::string absolute(const std::string& p) {
  std::error_code ec;
  fs::path a = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return a.empty() ? p : a.string();
}

// Writes `text` to `path` (replaceFile: no half-written file, a symlink replaced rather than
// written through); an existing file only with --force.
bool writeOutput(const std::string& path, const std::string& text, bool force, std::string& error) {
  std::error_code ec;
  fs::file_status st = fs::symlink_status(path, ec);
  if (fs::exists(st)) {
    if (fs::is_directory(st)) {
      error = "'" + path + "' is a folder; name the descriptor file to write";
      return false;
    }
    if (!force) {
      error = "'" + path + "' exists; use --force to replace it";
      return false;
    }
  }
  fs::path target(path);
  fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  if (!fs::is_directory(dir, ec)) {
    error = "cannot write '" + path + "': no folder '" + dir.string() + "'";
    return false;
  }
  constexpr auto kReadable = fs::perms::owner_read | fs::perms::owner_write |
                             fs::perms::group_read | fs::perms::others_read;
  return replaceFile(target, text, kReadable, error);
}

}  // namespace

int runDeploy(const DeployOptions& options) {
  // The hosts: IceGrid node name -> the address its offerers listen on.
  std::vector<launch::DeployNode> nodes;
  std::map<std::string, std::string> addressOf;
  std::string error, key, value;
  for (const std::string& h : options.hosts) {
    if (!splitPair(h, "--host", "NODE=ADDRESS", key, value, error)) return usageError(error);
    if (!plainName(key, false))
      return usageError("--host " + h + ": '" + key +
                        "' is not a node name (letters, digits, . _ -)");
    if (!plainName(value, true))
      return usageError("--host " + h + ": '" + value + "' is not a host name or address");
    if (!addressOf.emplace(key, value).second)
      return usageError("--host " + h + ": node '" + key + "' is named twice");
    nodes.push_back({key, value});
  }
  std::string defaultNode = options.defaultNode.value_or(nodes.front().name);
  if (!addressOf.contains(defaultNode))
    return usageError("--default-node " + defaultNode + ": no --host names node '" + defaultNode +
                      "'");

  // The same loading and checks as scc run: a RemoteState whose group is missing is an error at
  // its line. The plugins are the offerers' to load, on their hosts.
  Session session(options.diagnostics);
  launch::TopGroupRequest request{.who = "scc deploy",
                                  .groupFile = options.groupFile,
                                  .paths = options.paths,
                                  .profile = options.profile,
                                  .loadPlugins = false};
  launch::TopGroup loaded;
  if (auto failure = launch::loadTopGroup(
          session.workspace, request, [&] { return session.finish() == kExitOk; }, loaded)) {
    return failure->message.empty() ? failure->status : usageError(failure->message);
  }
  const model::Group& top = *loaded.group;
  fs::path packageRoot = resolve::packageRootOf(options.groupFile);

  // One server per group the top group reaches (scc run keeps the top group in its process).
  std::vector<std::string> groups;
  for (const model::Group* g : loaded.closure) {
    if (g != &top || options.includeTop) groups.push_back(g->name);
  }
  if (groups.empty()) {
    return usageError("group '" + top.name + "' (" + options.groupFile +
                      ") reaches no other group through RemoteStates: there is nothing to deploy "
                      "(--include-top deploys its own offerer)");
  }
  std::map<std::string, std::string> nodeOf;
  for (const std::string& p : options.places) {
    if (!splitPair(p, "--place", "GROUP=NODE", key, value, error)) return usageError(error);
    if (std::find(groups.begin(), groups.end(), key) == groups.end())
      return usageError("--place " + p + ": '" + key +
                        "' is not one of the groups to deploy: " + quotedList(groups));
    if (!addressOf.contains(value))
      return usageError("--place " + p + ": no --host names node '" + value + "'");
    if (!nodeOf.emplace(key, value).second)
      return usageError("--place " + p + ": group '" + key + "' is placed twice");
  }

  launch::DeployPlan plan;
  plan.application = options.application.value_or(top.name);
  if (!plainName(plan.application, false))
    return usageError("--application " + plan.application + ": letters, digits and . _ - only");
  plan.comment = "Written by scc deploy for the statechart group " + top.name + " (" +
                 absolute(top.file.string()) +
                 "); add it with: icegridadmin -e 'application add FILE'. See scc-deploy(1).";
  plan.offerer = options.offerer ? *options.offerer : defaultOfferer();
  plan.nodes = nodes;
  // The offerers find the groups where this scc does: absolute paths (the same on every host).
  for (const std::string& p : options.paths.packagePath)
    plan.arguments.insert(plan.arguments.end(), {"--package-path", absolute(p)});
  plan.arguments.insert(plan.arguments.end(), {"--package-path", absolute(packageRoot.string())});
  if (options.paths.noDefaultPackagePath) plan.arguments.emplace_back("--no-default-package-path");
  if (options.profile) plan.arguments.insert(plan.arguments.end(), {"--profile", *options.profile});
  for (const std::string& p : options.plugins)
    plan.arguments.insert(plan.arguments.end(), {"--plugin", absolute(p)});
  for (const std::string& p : options.pluginPaths)
    plan.arguments.insert(plan.arguments.end(), {"--plugin-path", absolute(p)});
  for (const std::string& g : groups) {
    auto placed = nodeOf.find(g);
    std::string node = placed != nodeOf.end() ? placed->second : defaultNode;
    plan.servers.push_back({g, node, addressOf[node]});
  }

  std::string xml = launch::writeDeployDescriptor(plan, error);
  if (xml.empty()) {
    std::cerr << "scc deploy: " << error << '\n';
    return kExitInternal;
  }
  if (!options.output || *options.output == "-") {
    std::cout << xml;
    return std::cout ? kExitOk : kExitInternal;
  }
  if (!writeOutput(*options.output, xml, options.force, error)) return usageError(error);
  for (const launch::DeployServer& s : plan.servers)
    std::cerr << "scc deploy: group " << s.group << " on node " << s.node << " (" << s.address
              << ")\n";
  return kExitOk;
}

}  // namespace scc::tools
