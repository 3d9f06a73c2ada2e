// The implementation behind scc_tooling_create(): clone's rewriting and lint.
#include <clang/Tooling/Core/Replacement.h>
#include <llvm/Support/raw_ostream.h>

#include "scc/support/Files.h"
#include "scc/tooling/ClangRunner.h"
#include "scc/tooling/GroupRenamer.h"
#include "scc/tooling/LintChecks.h"
#include "scc/tooling/RealPath.h"
#include "scc/tooling/RewriteRun.h"
#include "scc/tooling/Tooling.h"

namespace scc::tooling {
namespace fs = std::filesystem;

namespace {

class ToolingImpl : public Tooling {
 public:
  std::map<fs::path, std::string> rewrite(const std::vector<RewriteJob>& jobs,
                                          const RewriteOptions& options, SourceManager& sources,
                                          DiagnosticEngine& diags) override {
    std::string pchError;
    std::vector<JobEdits> found = findEdits(jobs, options, pchError);
    if (!pchError.empty()) {
      // Nothing is wrong with the user's code, but the clone takes far longer: say why, once.
      llvm::errs() << "scc clone: note: the precompiled header of " << options.sharedHeaders.front()
                   << " could not be built, so every file is parsed without it (slower): "
                   << pchError << "\n";
    }
    std::map<fs::path, std::string> out;
    for (std::size_t j = 0; j < jobs.size(); ++j) {
      for (const auto& [index, failure] : found[j].failures)
        reportFailure(jobs[j].files[index], failure, Rule::CloneCodeUnparsable, sources, diags);
      if (found[j].failures.empty()) apply(jobs[j], found[j].result, sources, diags, out);
    }
    return out;
  }

  void lint(const LintJob& job, SourceManager& sources, DiagnosticEngine& diags) override {
    lintGroup(job, sources, diags);
  }

 private:
  // Adds the rewritten text of each of the job's files to `out`, or none if one fails.
  static void apply(const RewriteJob& job, const RenameResult& result, SourceManager& sources,
                    DiagnosticEngine& diags, std::map<fs::path, std::string>& out) {
    reportMacroNames(result, sources, diags);
    std::map<fs::path, std::string> texts;
    for (const fs::path& f : job.files) {
      std::string error;
      auto text = readFile(f, error);
      if (!text) {
        diags.report(Rule::IoUnreadable, SourceLoc{sources.addPath(f.string()), 0, 0, 0}, error);
        return;
      }
      auto it = result.edits.find(realPath(f));
      if (it == result.edits.end()) {
        texts[f] = std::move(*text);
        continue;
      }
      auto edited = applyEdits(*text, it->second, f);
      if (!edited) {
        diags.report(Rule::CloneCodeUnparsable, SourceLoc{sources.addPath(f.string()), 0, 0, 0},
                     "the names to change overlap: " + llvm::toString(edited.takeError()));
        return;
      }
      texts[f] = std::move(*edited);
    }
    out.merge(texts);
  }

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
