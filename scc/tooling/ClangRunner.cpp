#include "scc/tooling/ClangRunner.h"

#include <clang/Basic/Diagnostic.h>
#include <clang/Basic/SourceManager.h>
#include <clang/Tooling/ArgumentsAdjusters.h>
#include <clang/Tooling/CompilationDatabase.h>
#include <clang/Tooling/Tooling.h>
#include <llvm/Support/VirtualFileSystem.h>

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
    if (level < clang::DiagnosticsEngine::Error || failure) return;
    failure.emplace();
    llvm::SmallString<128> text;
    info.FormatDiagnostic(text);
    failure->message = text.str().str();
    if (info.hasSourceManager() && info.getLocation().isValid()) {
      clang::PresumedLoc p = info.getSourceManager().getPresumedLoc(info.getLocation());
      if (p.isValid()) {
        failure->file = p.getFilename();
        failure->line = p.getLine();
        failure->column = p.getColumn();
      }
    }
  }
  std::optional<ParseFailure> failure;
};

class Factory : public clang::tooling::FrontendActionFactory {
 public:
  explicit Factory(const ActionMaker& make) : make_(make) {}
  std::unique_ptr<clang::FrontendAction> create() override { return make_(); }

 private:
  const ActionMaker& make_;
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

FileParser::FileParser(const RunSpec& spec, std::vector<std::string> extraArgs)
    : extraArgs_(std::move(extraArgs)) {
  std::unique_ptr<clang::tooling::CompilationDatabase> build;
  if (!spec.compileCommandsDir.empty()) {
    std::string error;
    build = clang::tooling::CompilationDatabase::autoDetectFromDirectory(
        spec.compileCommandsDir.string(), error);
  }
  db_ = std::make_unique<FallbackDatabase>(std::move(build), spec.compileArgs);
  // -fno-caret-diagnostics: not even Clang's "1 error generated." line, which would be printed
  // for a group's shared unit that does not compile (its files are then parsed one by one).
  extraArgs_.insert(extraArgs_.begin(), {"-resource-dir=" SCC_CLANG_RESOURCE_DIR,
                                         "-Wno-unknown-warning-option", "-fno-caret-diagnostics"});
}

FileParser::~FileParser() = default;

llvm::IntrusiveRefCntPtr<clang::FileManager> newFileManager() {
  return llvm::makeIntrusiveRefCnt<clang::FileManager>(clang::FileSystemOptions(),
                                                       llvm::vfs::createPhysicalFileSystem());
}

std::optional<ParseFailure> FileParser::parse(const fs::path& file, const ActionMaker& make,
                                              clang::FileManager* files) const {
  // One tool per file, so that each file's first error is its own.
  // A file system of its own: ClangTool moves its working directory to each command's folder,
  // which on the real one would be the whole process's (and so every thread's).
  clang::tooling::ClangTool tool(*db_, {file.string()},
                                 std::make_shared<clang::PCHContainerOperations>(),
                                 llvm::vfs::createPhysicalFileSystem(), files);
  tool.appendArgumentsAdjuster(clang::tooling::getInsertArgumentAdjuster(
      extraArgs_, clang::tooling::ArgumentInsertPosition::END));
  FirstErrorConsumer errors;
  tool.setDiagnosticConsumer(&errors);
  tool.setPrintErrorMessage(false);  // the failure is the caller's to report
  Factory factory(make);
  int status = tool.run(&factory);
  if (errors.failure) return errors.failure;
  if (status != 0) return ParseFailure{"Clang could not run on it", "", 0, 0};
  return std::nullopt;
}

void reportFailure(const fs::path& file, const ParseFailure& failure, Rule rule,
                   SourceManager& sources, DiagnosticEngine& diags) {
  SourceLoc at{sources.addPath(file.string()), 0, 0, 0};
  if (!failure.file.empty()) {
    std::string error;
    if (auto text = readFile(failure.file, error)) {
      FileId id = sources.addFile(failure.file, std::move(*text));
      at = SourceLoc{id, failure.line, failure.column, 0};
    }
  }
  diags.report(rule, at, "the code does not compile: " + failure.message)
      .note(SourceLoc{sources.addPath(file.string()), 0, 0, 0}, "while parsing this file");
}

bool runOnFiles(const RunSpec& spec, const ActionMaker& makeAction, Rule rule,
                SourceManager& sources, DiagnosticEngine& diags) {
  FileParser parser(spec, {});
  bool ok = true;
  for (const fs::path& file : spec.files) {
    if (auto failure = parser.parse(file, makeAction, nullptr)) {
      ok = false;
      reportFailure(file, *failure, rule, sources, diags);
    }
  }
  return ok;
}

}  // namespace scc::tooling
