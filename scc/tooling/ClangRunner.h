#pragma once
// Runs a Clang frontend action over C++ files with given flags or a compile_commands.json,
// with Clang's own diagnostics collected instead of printed: the first error of a file that
// does not compile is reported as one scc diagnostic (`rule`).
#include <clang/Basic/FileManager.h>
#include <clang/Frontend/FrontendAction.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scc/support/DiagnosticEngine.h"

namespace clang::tooling {
class CompilationDatabase;
}

namespace scc::tooling {

struct RunSpec {
  std::vector<std::filesystem::path> files;
  std::vector<std::string> compileArgs;      // used for files the database does not know
  std::filesystem::path compileCommandsDir;  // empty: none
};

using ActionMaker = std::function<std::unique_ptr<clang::FrontendAction>()>;

// Why a file did not compile: Clang's first error and where it is.
struct ParseFailure {
  std::string message, file;
  unsigned line = 0, column = 0;
};

// Parses single files with the flags of a RunSpec. parse() may be called from several
// threads at once, each with its own FileManager or none.
class FileParser {
 public:
  // `extraArgs` go after each file's flags (-include-pch ... for clone's rewriting).
  FileParser(const RunSpec& spec, std::vector<std::string> extraArgs);
  ~FileParser();
  FileParser(const FileParser&) = delete;
  FileParser& operator=(const FileParser&) = delete;

  // Runs one action made by `make` on `file`; nothing when the file compiled. `files` (may be
  // null) caches what the file system said across calls, so that the headers of many files are
  // looked up once; it resolves relative paths against scc's working directory, not the
  // command's, so it is only for flags with absolute paths.
  std::optional<ParseFailure> parse(const std::filesystem::path& file, const ActionMaker& make,
                                    clang::FileManager* files) const;

 private:
  std::unique_ptr<clang::tooling::CompilationDatabase> db_;
  std::vector<std::string> extraArgs_;
};

// A FileManager on the real file system, for one thread's FileParser::parse calls.
llvm::IntrusiveRefCntPtr<clang::FileManager> newFileManager();

// Reports `failure` of `file` as the scc diagnostic `rule`.
void reportFailure(const std::filesystem::path& file, const ParseFailure& failure, Rule rule,
                   SourceManager& sources, DiagnosticEngine& diags);

// Calls `makeAction` once per file, one file after another. Returns false if some file had a
// compile error.
bool runOnFiles(const RunSpec& spec, const ActionMaker& makeAction, Rule rule,
                SourceManager& sources, DiagnosticEngine& diags);

}  // namespace scc::tooling
