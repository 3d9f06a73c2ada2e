#include "scc/tooling/ClangRunner.h"

#include <clang/Basic/Diagnostic.h>
#include <clang/Basic/SourceManager.h>
#include <clang/Tooling/ArgumentsAdjusters.h>
#include <clang/Tooling/CompilationDatabase.h>
#include <clang/Tooling/Tooling.h>

#include "scc/support/Files.h"

namespace scc::tooling {
namespace fs = std::filesystem;

namespace {

// The first error of each file, kept to be reported as an scc diagnostic.
class FirstErrorConsumer : public clang::DiagnosticConsumer {
 public:
  void HandleDiagnostic(clang::DiagnosticsEngine::Level level,
                        const clang::Diagnostic& info) override {
    clang::DiagnosticConsumer::HandleDiagnostic(level, info);
    if (level < clang::DiagnosticsEngine::Error || found) return;
    found = true;
    llvm::SmallString<128> text;
    info.FormatDiagnostic(text);
    message = text.str().str();
    if (info.hasSourceManager() && info.getLocation().isValid()) {
      clang::PresumedLoc p = info.getSourceManager().getPresumedLoc(info.getLocation());
      if (p.isValid()) {
        file = p.getFilename();
        line = p.getLine();
        column = p.getColumn();
      }
    }
  }
  bool found = false;
  std::string message, file;
  unsigned line = 0, column = 0;
};

class Factory : public clang::tooling::FrontendActionFactory {
 public:
  explicit Factory(const std::function<std::unique_ptr<clang::FrontendAction>()>& make)
      : make_(make) {}
  std::unique_ptr<clang::FrontendAction> create() override { return make_(); }

 private:
  const std::function<std::unique_ptr<clang::FrontendAction>()>& make_;
};

// Flags for a file the build's database does not know (a header, or no -p at all).
class FallbackDatabase : public clang::tooling::CompilationDatabase {
 public:
  FallbackDatabase(std::unique_ptr<clang::tooling::CompilationDatabase> build,
                   std::vector<std::string> args)
      : build_(std::move(build)), args_(std::move(args)) {}
  std::vector<clang::tooling::CompileCommand> getCompileCommands(
      llvm::StringRef file) const override {
    if (build_) {
      auto found = build_->getCompileCommands(file);
      if (!found.empty()) return found;
    }
    std::vector<std::string> cmd{"clang++"};
    cmd.insert(cmd.end(), args_.begin(), args_.end());
    if (fs::path(file.str()).extension() == ".h") cmd.insert(cmd.end(), {"-x", "c++-header"});
    cmd.push_back(file.str());
    return {clang::tooling::CompileCommand(fs::path(file.str()).parent_path().string(), file.str(),
                                           cmd, "")};
  }

 private:
  std::unique_ptr<clang::tooling::CompilationDatabase> build_;
  std::vector<std::string> args_;
};

}  // namespace

bool runOnFiles(const RunSpec& spec,
                const std::function<std::unique_ptr<clang::FrontendAction>()>& makeAction,
                Rule rule, SourceManager& sources, DiagnosticEngine& diags) {
  std::unique_ptr<clang::tooling::CompilationDatabase> build;
  if (!spec.compileCommandsDir.empty()) {
    std::string error;
    build = clang::tooling::CompilationDatabase::autoDetectFromDirectory(
        spec.compileCommandsDir.string(), error);
  }
  FallbackDatabase db(std::move(build), spec.compileArgs);
  bool ok = true;
  // One tool per file, so that each file's first error is its own.
  for (const fs::path& file : spec.files) {
    clang::tooling::ClangTool tool(db, {file.string()});
    tool.appendArgumentsAdjuster(clang::tooling::getInsertArgumentAdjuster(
        {"-resource-dir=" SCC_CLANG_RESOURCE_DIR, "-Wno-unknown-warning-option"},
        clang::tooling::ArgumentInsertPosition::END));
    FirstErrorConsumer errors;
    tool.setDiagnosticConsumer(&errors);
    Factory factory(makeAction);
    int status = tool.run(&factory);
    if (status == 0 && !errors.found) continue;
    ok = false;
    SourceLoc at{sources.addPath(file.string()), 0, 0, 0};
    std::string why = errors.found ? errors.message : "Clang could not run on it";
    if (errors.found && !errors.file.empty()) {
      std::string error;
      if (auto text = readFile(errors.file, error)) {
        FileId id = sources.addFile(errors.file, std::move(*text));
        at = SourceLoc{id, errors.line, errors.column, 0};
      }
    }
    diags.report(rule, at, "the code does not compile: " + why)
        .note(SourceLoc{sources.addPath(file.string()), 0, 0, 0}, "while parsing this file");
  }
  return ok;
}

}  // namespace scc::tooling
