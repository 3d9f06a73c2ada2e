#pragma once
// The one spelling of a file's path that clone's rewriting keys its edits by: the same file
// reached through different relative paths, `..` or symbolic links must have the same edits.
#include <filesystem>
#include <string>

namespace scc::tooling {

inline std::string realPath(const std::filesystem::path& p) {
  std::error_code ec;
  return std::filesystem::weakly_canonical(p, ec).string();
}

}  // namespace scc::tooling
