// The implementation behind scc_tooling_create(): clone's rewriting and lint.
#include <clang/Tooling/Core/Replacement.h>

#include "scc/support/Files.h"
#include "scc/tooling/ClangRunner.h"
#include "scc/tooling/GroupRenamer.h"
#include "scc/tooling/LintChecks.h"
#include "scc/tooling/Tooling.h"

namespace scc::tooling {
namespace fs = std::filesystem;

namespace {

std::string realPath(const fs::path& p) {
  std::error_code ec;
  return fs::weakly_canonical(p, ec).string();
}

class ToolingImpl : public Tooling {
 public:
  std::map<fs::path, std::string> rewrite(const RewriteJob& job, SourceManager& sources,
                                          DiagnosticEngine& diags) override {
    RenameRules rules(job.renames, job.renamedFiles);
    RenameResult result;
    for (const fs::path& f : job.files)
      result.files.insert(realPath(f));
    RunSpec spec{job.files, job.compileArgs, {}};
    if (!runOnFiles(
            spec, [&] { return makeRenameAction(rules, result); }, Rule::CloneCodeUnparsable,
            sources, diags)) {
      return {};
    }
    reportMacroNames(result, sources, diags);
    std::map<fs::path, std::string> out;
    for (const fs::path& f : job.files) {
      std::string error;
      auto text = readFile(f, error);
      if (!text) {
        diags.report(Rule::IoUnreadable, SourceLoc{sources.addPath(f.string()), 0, 0, 0}, error);
        return {};
      }
      auto edited = applyEdits(*text, result.edits[realPath(f)], f);
      if (!edited) {
        diags.report(Rule::CloneCodeUnparsable, SourceLoc{sources.addPath(f.string()), 0, 0, 0},
                     "the names to change overlap: " + llvm::toString(edited.takeError()));
        return {};
      }
      out[f] = std::move(*edited);
    }
    return out;
  }

  void lint(const LintJob& job, SourceManager& sources, DiagnosticEngine& diags) override {
    lintGroup(job, sources, diags);
  }

 private:
  static llvm::Expected<std::string> applyEdits(const std::string& text,
                                                const std::set<Edit>& edits, const fs::path& file) {
    clang::tooling::Replacements replacements;
    for (const Edit& e : edits) {
      if (auto error = replacements.add(
              clang::tooling::Replacement(file.string(), e.offset, e.length, e.text))) {
        return llvm::Expected<std::string>(std::move(error));
      }
    }
    return clang::tooling::applyAllReplacements(text, replacements);
  }

  static void reportMacroNames(const RenameResult& result, SourceManager& sources,
                               DiagnosticEngine& diags) {
    for (const auto& [path, offset, name] : result.inMacros) {
      std::string error;
      auto text = readFile(path, error);
      SourceLoc at{sources.addPath(path), 0, 0, 0};
      if (text) {
        FileId id = sources.addFile(path, std::move(*text));
        at = sources.locationOf(id, offset);
      }
      diags.report(Rule::CloneNameInMacro, at,
                   "'" + name +
                       "' is used here through a macro, which scc clone does not rewrite; it stays "
                       "unchanged");
    }
  }
};

}  // namespace

}  // namespace scc::tooling

extern "C" __attribute__((visibility("default"))) scc::tooling::Tooling* scc_tooling_create() {
  return new scc::tooling::ToolingImpl();
}
