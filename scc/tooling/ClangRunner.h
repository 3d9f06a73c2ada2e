#pragma once
// Runs a Clang frontend action over C++ files with given flags or a compile_commands.json,
// with Clang's own diagnostics collected instead of printed: the first error of a file that
// does not compile is reported as one scc diagnostic (`rule`).
#include <clang/Frontend/FrontendAction.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "scc/support/DiagnosticEngine.h"

namespace scc::tooling {

struct RunSpec {
  std::vector<std::filesystem::path> files;
  std::vector<std::string> compileArgs;      // used for files the database does not know
  std::filesystem::path compileCommandsDir;  // empty: none
};

// Calls `makeAction` once per file. Returns false if some file had a compile error.
bool runOnFiles(const RunSpec& spec,
                const std::function<std::unique_ptr<clang::FrontendAction>()>& makeAction,
                Rule rule, SourceManager& sources, DiagnosticEngine& diags);

}  // namespace scc::tooling
