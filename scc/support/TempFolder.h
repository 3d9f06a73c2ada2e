#pragma once
// A private temporary folder, made with mkdtemp(3) (mode 0700, a name no one can guess) and
// removed with everything in it when the object goes: a test's run (scc test), the generated
// headers clone and lint compile the user code with.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace scc {

class TempFolder {
 public:
  // <$TMPDIR, else /tmp>/<prefix>.XXXXXX. Nullopt and `error` set when it cannot be made.
  static std::optional<TempFolder> create(std::string& error, std::string_view prefix = "scc");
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

}  // namespace scc
