#pragma once
// The folder a command may write into, and the check that a file stays inside it.
#include <filesystem>
#include <mutex>
#include <string>
#include <unordered_map>

namespace scc {

// Like isWithin(root, path) for many files, but symbolic links are resolved once per folder
// rather than once per file: scc generate writes ~10k files into ~100 folders, and resolving
// every path cost about a dozen system calls per file. Thread-safe.
class OutputFolder {
 public:
  explicit OutputFolder(std::filesystem::path root);

  [[nodiscard]] const std::filesystem::path& root() const { return root_; }

  // True if `path` (absolute, or relative to the current folder) lies inside the root once the
  // links of its existing part are resolved: its folder is inside, and the file is not a link
  // that leads out.
  [[nodiscard]] bool admits(const std::filesystem::path& path) const;

 private:
  std::filesystem::path root_;
  mutable std::mutex mutex_;
  mutable std::unordered_map<std::string, bool> folders_;  // folder as given -> inside the root?
};

}  // namespace scc
