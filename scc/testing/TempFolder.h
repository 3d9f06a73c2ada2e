#pragma once
// A private folder for one test's run (its result, trace and output), made with mkdtemp(3)
// (mode 0700, a fresh name) and removed with everything in it when the test is done.
#include <filesystem>
#include <optional>
#include <string>

namespace scc::testing {

class TempFolder {
 public:
  // In $TMPDIR, else /tmp. Nullopt and `error` set when it cannot be made.
  static std::optional<TempFolder> create(std::string& error);
  TempFolder(TempFolder&& other) noexcept : path_(std::move(other.path_)) { other.path_.clear(); }
  TempFolder& operator=(TempFolder&&) = delete;
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  ~TempFolder();

  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  explicit TempFolder(std::filesystem::path path) : path_(std::move(path)) {}
  std::filesystem::path path_;
};

}  // namespace scc::testing
