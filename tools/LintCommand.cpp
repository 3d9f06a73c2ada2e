// scc lint: Clang-based checks of a group's user code against the rules of the paper (3.3.4:
// short coordination phases, stoppable run()) and against the state's XML.
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>

#include "scc/support/TempFolder.h"
#include "scc/usercode/CompileFlags.h"
#include "scc/usercode/ToolingLoader.h"
#include "tools/Commands.h"
#include "tools/Session.h"

namespace scc::tools {
namespace fs = std::filesystem;

namespace {

std::vector<std::string> names(const std::vector<model::Parameter>& params) {
  std::vector<std::string> out;
  for (const model::Parameter& p : params)
    out.push_back(p.name);
  return out;
}

tooling::LintJob jobFor(const model::Group& g, const LintOptions& options) {
  tooling::LintJob job;
  job.group = g.name;
  job.groupDir = fs::absolute(g.dir);  // Clang runs each file in its own folder
  if (options.buildDir) job.compileCommandsDir = fs::absolute(*options.buildDir);
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(g.dir, ec)) {
    if (e.path().extension() == ".cpp") job.files.push_back(fs::absolute(e.path()));
  }
  std::sort(job.files.begin(), job.files.end());
  for (const model::StateEntry& e : g.states) {
    if (!e.state) continue;
    job.states.push_back({e.state->name, names(e.state->inputs), names(e.state->outputs),
                          names(e.state->locals), g.dir / e.filename});
  }
  return job;
}

}  // namespace

int runLint(const LintOptions& options) {
  Session session(options.diagnostics);
  std::vector<fs::path> roots;
  for (const std::string& f : options.groupFiles) {
    std::error_code ec;
    if (!fs::is_regular_file(f, ec) || fs::path(f).extension() != ".scgxml") {
      std::cerr << "scc lint: '" << f << "' is not a group file (*.scgxml)\n";
      return kExitUsage;
    }
    roots.push_back(resolve::packageRootOf(f));
  }
  session.setUpPackagePath(options.paths, roots);
  session.workspace.load();
  std::map<fs::path, const model::Group*> byFile;
  for (const auto& g : session.workspace.groups())
    byFile.emplace(fs::weakly_canonical(g->file), g.get());
  std::vector<const model::Group*> groups;
  for (const std::string& f : options.groupFiles) {
    auto it = byFile.find(fs::weakly_canonical(f));
    if (it == byFile.end()) return session.finish() == kExitOk ? kExitUsage : kExitDiagnostics;
    groups.push_back(it->second);
  }
  if (session.diags.hasErrors()) return session.finish();
  for (const model::Group* g : groups) {
    tooling::LintJob job = jobFor(*g, options);
    if (job.files.empty()) continue;
    std::string error;
    tooling::Tooling* tool = usercode::loadTooling(error);
    if (tool == nullptr) {
      session.diags.report(Rule::LintNoTooling,
                           SourceLoc{session.sources.addPath(g->file.string()), 0, 0, 0},
                           "scc lint needs scc's Clang library, but " + error);
      break;
    }
    auto scratch = TempFolder::create(error);
    if (!scratch) {
      session.diags.report(
          Rule::GenerateWriteFailed, SourceLoc{session.sources.addPath(g->file.string()), 0, 0, 0},
          "scc lint parses the group's C++ with its generated headers, but " + error);
      break;
    }
    auto flags = usercode::groupCompileFlags(session.workspace, *g, scratch->path());
    if (!flags) continue;
    job.compileArgs = *flags;
    tool->lint(job, session.sources, session.diags);
  }
  return session.finish();
}

}  // namespace scc::tools
