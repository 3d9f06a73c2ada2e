// scc validate: schema and semantic checks of statechart groups.
#include <algorithm>
#include <filesystem>

#include "scc/check/Validator.h"
#include "tools/Commands.h"
#include "tools/Session.h"

namespace scc::tools {
namespace fs = std::filesystem;

namespace {

bool anyFileUnder(const std::vector<fs::path>& files, const fs::path& root) {
  std::error_code ec;
  fs::path base = fs::weakly_canonical(root, ec);
  for (const fs::path& f : files) {
    fs::path p = fs::weakly_canonical(f, ec);
    if (std::mismatch(base.begin(), base.end(), p.begin(), p.end()).first == base.end())
      return true;
  }
  return false;
}

}  // namespace

int runValidate(const ValidateOptions& options) {
  Session session(options.diagnostics);
  if (options.unresolved == "warn") {
    session.diags.overrideSeverity(Rule::RemoteGroupUnresolved, Severity::Warning);
  }
  std::vector<fs::path> roots;
  for (const std::string& input : options.inputs) {
    std::error_code ec;
    fs::path p(input);
    if (!fs::exists(p, ec)) {
      session.diags.report(Rule::IoUnreadable, SourceLoc{session.sources.addPath(input), 0, 0, 0},
                           "no such file or folder");
      continue;
    }
    if (fs::is_regular_file(p, ec) && p.extension() != ".scgxml") {
      session.diags.report(Rule::NoGroupsFound, SourceLoc{session.sources.addPath(input), 0, 0, 0},
                           "not a statechart group file (*.scgxml); pass the group file or a "
                           "folder that holds groups");
      continue;
    }
    roots.push_back(p);
  }
  // A group file brings its package along (its profiles and its sibling groups).
  std::vector<fs::path> searchRoots;
  for (const fs::path& root : roots) {
    std::error_code ec;
    searchRoots.push_back(fs::is_regular_file(root, ec) ? resolve::packageRootOf(root) : root);
  }
  session.setUpPackagePath(options.paths, searchRoots);
  session.workspace.load();

  std::vector<const model::Group*> groups;
  const auto under = session.workspace.groupsUnder(roots);
  for (std::size_t k = 0; k < roots.size(); ++k) {
    const auto& found = under[k];
    if (found.empty() && !anyFileUnder(session.workspace.groupFilesFound(), roots[k])) {
      session.diags.report(Rule::NoGroupsFound,
                           SourceLoc{session.sources.addPath(roots[k].string()), 0, 0, 0},
                           "no statechart group (*.scgxml) found here");
    }
    groups.insert(groups.end(), found.begin(), found.end());
  }
  check::ValidateOptions checkOptions;
  checkOptions.profile = options.profile;
  check::validate(session.workspace, groups, checkOptions);
  return session.finish();
}

}  // namespace scc::tools
