#include "scc/support/OutputFolder.h"

#include <sys/stat.h>

#include "scc/support/Files.h"

namespace scc {
namespace fs = std::filesystem;

OutputFolder::OutputFolder(fs::path root) : root_(std::move(root)) {}

bool OutputFolder::admits(const fs::path& path) const {
  fs::path folder = path.parent_path();
  bool inside = false;
  {
    std::lock_guard lock(mutex_);
    auto it = folders_.find(folder.native());
    if (it == folders_.end()) it = folders_.emplace(folder.native(), isWithin(root_, folder)).first;
    inside = it->second;
  }
  if (!inside || path.filename().empty() || path.filename() == "..") return false;
  // The folder is inside; only the file itself can still lead out, as a symbolic link.
  struct stat st{};
  if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) return true;
  return isWithin(root_, path);
}

}  // namespace scc
