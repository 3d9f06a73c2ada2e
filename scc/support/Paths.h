#pragma once
// Where scc finds what it ships: the default package path.
#include <filesystem>
#include <vector>

namespace scc {

// The folder of the running executable.
std::filesystem::path executableDir();

// The packages scc ships (SccUtility, ...): <prefix>/share/scc/packages for an installed scc,
// the source tree's packages/ when it runs from its build tree. SCC_DEFAULT_PACKAGE_PATH
// (colon-separated) replaces it.
std::vector<std::filesystem::path> defaultPackagePath();

// Splits a colon-separated path list, skipping empty entries.
std::vector<std::filesystem::path> splitPathList(const char* list);

}  // namespace scc
