#include "scc/support/Paths.h"

#include <cstdlib>
#include <string>
#include <string_view>

namespace scc {
namespace fs = std::filesystem;

fs::path executableDir() {
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::current_path() : exe.parent_path();
}

std::vector<fs::path> splitPathList(const char* list) {
  std::vector<fs::path> out;
  if (list == nullptr) return out;
  std::string_view rest(list);
  while (!rest.empty()) {
    std::size_t colon = rest.find(':');
    std::string_view item = rest.substr(0, colon);
    if (!item.empty()) out.emplace_back(item);
    if (colon == std::string_view::npos) break;
    rest.remove_prefix(colon + 1);
  }
  return out;
}

std::vector<fs::path> defaultPackagePath() {
  if (const char* env = std::getenv("SCC_DEFAULT_PACKAGE_PATH")) return splitPathList(env);
  std::error_code ec;
  fs::path installed = executableDir() / ".." / "share" / "scc" / "packages";
  if (fs::is_directory(installed, ec)) return {fs::weakly_canonical(installed, ec)};
  return {fs::path(SCC_SOURCE_PACKAGES_DIR)};
}

}  // namespace scc
