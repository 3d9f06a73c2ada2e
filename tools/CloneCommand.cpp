// scc clone: copy statechart groups, and every group they use that has no clone yet, under a
// prefix (paper 4.4, figure 8), so that a skill moves to another robot without manual edits.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>

#include "scc/clone/ClonePlan.h"
#include "scc/clone/CloneWriter.h"
#include "scc/clone/GroupCloner.h"
#include "scc/clone/PlanText.h"
#include "scc/clone/ProfilesFile.h"
#include "scc/support/ParallelFor.h"
#include "scc/support/Paths.h"
#include "scc/usercode/CloneCode.h"
#include "tools/Commands.h"
#include "tools/Session.h"

namespace scc::tools {
namespace fs = std::filesystem;

namespace {

bool isGroupFile(const std::string& arg) {
  return fs::path(arg).extension() == ".scgxml";
}

// GROUP arguments are group names or group files; a file brings its package along.
std::vector<const model::Group*> findRoots(const CloneOptions& options, Session& session) {
  std::map<fs::path, const model::Group*> byFile;
  for (const auto& g : session.workspace.groups())
    byFile.emplace(fs::weakly_canonical(g->file), g.get());
  std::vector<const model::Group*> roots;
  for (const std::string& arg : options.groups) {
    const model::Group* g = nullptr;
    if (isGroupFile(arg)) {
      std::error_code ec;
      auto it = byFile.find(fs::weakly_canonical(arg, ec));
      if (it != byFile.end()) g = it->second;
    } else {
      g = session.workspace.findGroup(arg);
    }
    if (g == nullptr) {
      session.diags.report(
          Rule::CloneGroupUnknown, SourceLoc{session.sources.addPath(arg), 0, 0, 0},
          isGroupFile(arg) ? "no statechart group could be read from this file"
                           : "no group of this name on the package path; add its package with "
                             "--package-path");
      continue;
    }
    roots.push_back(g);
  }
  return roots;
}

}  // namespace

int runClone(const CloneOptions& options) {
  Session session(options.diagnostics);
  if (!clone::isValidPrefix(options.prefix)) {
    std::cerr << "scc clone: --prefix '" << options.prefix
              << "' must start a C++ identifier and a file name: letters, digits and '_', not a "
                 "digit first\n";
    return kExitUsage;
  }
  std::vector<fs::path> extraRoots;
  for (const std::string& arg : options.groups) {
    std::error_code ec;
    if (isGroupFile(arg) && fs::is_regular_file(arg, ec))
      extraRoots.push_back(resolve::packageRootOf(arg));
  }
  clone::CloneDestination destination;
  if (options.into) {
    std::error_code ec;
    destination.intoPackage = fs::weakly_canonical(fs::absolute(*options.into, ec), ec);
    // Clones made earlier into the same package are found, and reused, like any other.
    if (fs::is_directory(*destination.intoPackage, ec))
      extraRoots.push_back(*destination.intoPackage);
  }
  session.setUpPackagePath(options.paths, extraRoots);
  session.workspace.load();
  std::vector<const model::Group*> roots = findRoots(options, session);
  // A clone of files that could not all be read would be a different statechart.
  if (session.diags.hasErrors()) return session.finish();

  clone::PlanOptions planOptions;
  planOptions.prefix = options.prefix;
  planOptions.keep = options.keep;
  planOptions.shippedRoots = defaultPackagePath();
  clone::ClonePlan plan = clone::planClone(session.workspace, roots, planOptions);

  clone::UuidSource uuids(options.uuidSeed ? std::optional<std::uint64_t>(*options.uuidSeed)
                                           : std::nullopt);
  std::vector<clone::ClonedGroup> clones =
      clone::cloneGroups(session.workspace, plan, destination, uuids, session.diags);
  usercode::fillCodeAndCopies(session.workspace, plan, clones,
                              options.jobs != 0 ? options.jobs : defaultThreads());
  bool writable = clone::checkOutputs(clones, session.sources, session.diags);
  // --into: the profiles the clones name must be defined in the package they go to.
  std::optional<clone::ProfilesUpdate> profiles;
  if (destination.intoPackage && !clones.empty()) {
    profiles = clone::planProfiles(session.workspace, clones, *destination.intoPackage,
                                   defaultPackagePath(), session.sources, session.diags);
  }
  std::cout << clone::planText(plan, clones, options.dryRun);
  if (profiles) std::cout << clone::profilesPlanText(*profiles);
  if (options.dryRun || !writable || session.diags.hasErrors()) return session.finish();

  std::size_t written = clone::writeOutputs(clones, session.sources, session.diags);
  if (profiles && clone::writeProfilesFile(*profiles, session.sources, session.diags)) ++written;
  int status = session.finish();
  std::cout << "scc clone: " << written << " files written" << std::endl;
  return status;
}

}  // namespace scc::tools
