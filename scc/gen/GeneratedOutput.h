#pragma once
// Writing what scc generate makes: each file only inside the output folder the user gave,
// rewritten only when its contents change (so the build does not redo what depends on it),
// skeletons never over a file that exists (they are the user's from then on); and the depfile
// that lets Ninja and Make rerun scc generate when an XML file it read changes.
#include <atomic>
#include <filesystem>
#include <string>
#include <vector>

#include "scc/gen/GroupGenerator.h"
#include "scc/support/OutputFolder.h"

namespace scc::gen {

// Counted across the threads that write.
struct WriteCounts {
  std::atomic<int> written{0};
  std::atomic<int> unchanged{0};
};

enum class Written {
  Refused,    // reported: outside the folder, or the write failed
  Unchanged,  // the file held exactly this already
  Kept,       // a skeleton whose file exists: the user's, not touched
  Written,
};

// Writes `file` below `folder`; a `skeleton` is never written over an existing file. Problems
// are reported in `ws`'s diagnostics.
Written writeGenerated(const resolve::Workspace& ws, const OutputFolder& folder,
                       const GeneratedFile& file, bool skeleton, WriteCounts& counts);

// Writes the depfile "<first output>: <every file the groups' code was generated from>" (Ninja
// and CMake take one target per depfile; the other outputs come from the same command).
void writeDepfile(const resolve::Workspace& ws, const std::filesystem::path& depfile,
                  const std::filesystem::path& outDir,
                  const std::vector<const model::Group*>& groups);

}  // namespace scc::gen
