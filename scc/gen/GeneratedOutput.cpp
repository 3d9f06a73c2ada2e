#include "scc/gen/GeneratedOutput.h"

#include "scc/support/Files.h"

namespace scc::gen {
namespace fs = std::filesystem;

namespace {

SourceLoc fileLoc(const resolve::Workspace& ws, const fs::path& path) {
  return {ws.sources().addPath(path.string()), 0, 0, 0};
}

// Make's escapes, which Ninja's depfile parser reads too.
std::string escapeMake(const std::string& path) {
  std::string out;
  for (char c : path) {
    if (c == ' ' || c == '#' || c == ':') out += '\\';
    if (c == '$') out += '$';
    out += c;
  }
  return out;
}

}  // namespace

Written writeGenerated(const resolve::Workspace& ws, const OutputFolder& folder,
                       const GeneratedFile& file, bool skeleton, WriteCounts& counts) {
  fs::path dest = folder.root() / file.path;
  if (!folder.admits(dest)) {
    ws.diagnostics().report(Rule::GenerateOutsideOutput, fileLoc(ws, dest),
                            "refusing to write outside '" + folder.root().string() + "'");
    return Written::Refused;
  }
  std::error_code ec;
  if (skeleton && fs::exists(dest, ec)) return Written::Kept;
  std::string error;
  bool wrote = false;
  if (!writeFileIfChanged(dest, file.contents, error, &wrote)) {
    ws.diagnostics().report(Rule::GenerateWriteFailed, fileLoc(ws, dest), error);
    return Written::Refused;
  }
  (wrote ? counts.written : counts.unchanged)++;
  return wrote ? Written::Written : Written::Unchanged;
}

void writeDepfile(const resolve::Workspace& ws, const fs::path& depfile, const fs::path& outDir,
                  const std::vector<const model::Group*>& groups) {
  std::string rule;
  for (const model::Group* g : groups) {
    if (rule.empty()) {
      rule =
          escapeMake(fs::absolute(outDir / g->name / (g->name + "Plugin.generated.cpp")).string()) +
          ":";
    }
    for (const fs::path& p : generationInputs(ws, *g))
      rule += " " + escapeMake(fs::absolute(p).string());
  }
  std::string error;
  if (!writeFileIfChanged(depfile, rule + "\n", error))
    ws.diagnostics().report(Rule::GenerateWriteFailed, fileLoc(ws, depfile), error);
}

}  // namespace scc::gen
