#include "scc/usercode/CompileFlags.h"

#include "scc/gen/GroupGenerator.h"
#include "scc/support/Files.h"
#include "scc/support/Paths.h"

namespace scc::usercode {
namespace fs = std::filesystem;

namespace {

// The folder that holds scc's own headers (scc/runtime/GeneratedState.h, ...): installed, or
// the source tree.
fs::path sccIncludeDir() {
  std::error_code ec;
  fs::path installed = executableDir() / ".." / "include";
  if (fs::exists(installed / "scc" / "runtime" / "GeneratedState.h", ec))
    return fs::weakly_canonical(installed, ec);
  return SCC_SOURCE_INCLUDE_DIR;
}

}  // namespace

std::optional<std::vector<std::string>> groupCompileFlags(const resolve::Workspace& ws,
                                                          const model::Group& group,
                                                          const fs::path& scratch) {
  auto templates =
      gen::TemplateSet::load(gen::defaultTemplatesDir(), ws.sources(), ws.diagnostics());
  if (!templates) return std::nullopt;
  auto files = gen::generateGroup(ws, group, group.dir, *templates, ws.diagnostics());
  if (!files) return std::nullopt;
  for (const gen::GeneratedFile& f : *files) {
    std::string error;
    fs::create_directories((scratch / f.path).parent_path());
    if (!writeFileIfChanged(scratch / f.path, f.contents, error)) {
      ws.diagnostics().report(Rule::GenerateWriteFailed,
                              SourceLoc{ws.sources().addPath((scratch / f.path).string()), 0, 0, 0},
                              error);
      return std::nullopt;
    }
  }
  // The group's folders first, as scc_add_statechart_group has them.
  std::vector<std::string> flags = sharedCompileFlags();
  flags.insert(flags.begin() + 1, {"-I" + fs::absolute(scratch / group.name).string(),
                                   "-I" + fs::absolute(group.dir).string()});
  return flags;
}

// -std first: groupCompileFlags puts the group's folders after it.
std::vector<std::string> sharedCompileFlags() {
  return {"-std=c++20", "-I" + fs::absolute(sccIncludeDir()).string(),
          "-I" + fs::absolute(SCC_EIGEN_INCLUDE_DIR).string()};
}

}  // namespace scc::usercode
