#pragma once
// The interface between scc and its Clang libtooling library (libscc_tooling.so). scc loads
// the library with dlopen only when a command needs it (clone with C++ user code, lint), so
// that the commands that do not, scc validate first, never pay for loading Clang and LLVM.
// This header includes nothing of Clang.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "scc/support/DiagnosticEngine.h"

namespace scc::tooling {

// One group whose names change in the clones (cloned, or reused: then the existing clone's).
struct GroupRename {
  std::string from;  // HandGroup
  std::string to;    // ICubHandGroup
};

struct RewriteJob {
  std::vector<std::filesystem::path> files;         // the group's C++ files (absolute)
  std::filesystem::path groupDir;                   // only files in it are rewritten
  std::vector<std::string> compileArgs;             // -std=c++20 -I... (no file names)
  std::vector<GroupRename> renames;                 // renames[0] is the group being cloned
  std::map<std::string, std::string> renamedFiles;  // file names in the group folder: old -> new
};

// How Tooling::rewrite goes about it (speed only: the edits are the same).
struct RewriteOptions {
  unsigned threads = 1;                    // files parsed at once
  std::vector<std::string> sharedHeaders;  // every file includes them (<runtime/GeneratedState.h>)
  std::vector<std::string> sharedArgs;     // -std=... -I... that find them
  std::filesystem::path scratchDir;        // where their precompiled header goes
};

struct LintState {
  std::string name;  // the state (= its user class)
  std::vector<std::string> inputs, outputs, locals;
  std::filesystem::path xmlFile;
};

struct LintJob {
  std::string group;  // the group's namespace
  std::filesystem::path groupDir;
  std::vector<std::filesystem::path> files;  // the .cpp files to analyse
  std::vector<std::string> compileArgs;      // used when `compileCommandsDir` has no entry
  std::filesystem::path compileCommandsDir;  // -p BUILD_DIR (empty: none)
  std::vector<LintState> states;
};

class Tooling {
 public:
  virtual ~Tooling() = default;
  // The rewritten text of every file of the jobs' files (unchanged text for a file without
  // names to change); a job whose code could not be parsed (reported as SCC3006) has none.
  virtual std::map<std::filesystem::path, std::string> rewrite(const std::vector<RewriteJob>& jobs,
                                                               const RewriteOptions& options,
                                                               SourceManager& sources,
                                                               DiagnosticEngine& diags) = 0;
  // Reports SCC40xx warnings for the user code of one group.
  virtual void lint(const LintJob& job, SourceManager& sources, DiagnosticEngine& diags) = 0;
};

}  // namespace scc::tooling

// The library's one exported symbol; the caller owns the result.
extern "C" scc::tooling::Tooling* scc_tooling_create();
