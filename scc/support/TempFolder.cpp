#include "scc/support/TempFolder.h"

#include <stdlib.h>

#include <cerrno>
#include <cstring>

namespace scc {

std::optional<TempFolder> TempFolder::create(std::string& error, std::string_view prefix) {
  const char* base = std::getenv("TMPDIR");
  std::string pattern = std::string(base != nullptr && *base != '\0' ? base : "/tmp") + "/" +
                        std::string(prefix) + ".XXXXXX";
  if (mkdtemp(pattern.data()) == nullptr) {
    error = "cannot make a temporary folder (" + pattern + "): " + std::strerror(errno);
    return std::nullopt;
  }
  return TempFolder(pattern);
}

TempFolder::~TempFolder() {
  if (path_.empty()) return;
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

}  // namespace scc
