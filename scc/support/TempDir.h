#pragma once
// A private temporary folder (mkdtemp: 0700, a name no one can guess), removed with everything
// in it when the object goes.
#include <filesystem>

namespace scc {

class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  // Empty if the folder could not be made.
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace scc
