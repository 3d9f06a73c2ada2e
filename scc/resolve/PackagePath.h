#pragma once
// Where groups are found: the folders the user names, then SCC_PACKAGE_PATH, then the folders
// the command adds (the package of the group file given), then scc's own packages.
#include <filesystem>
#include <string>
#include <vector>

#include "scc/resolve/Workspace.h"

namespace scc::resolve {

struct PackagePathOptions {
  std::vector<std::string> packagePath;  // --package-path, in order
  bool noDefaultPackagePath = false;     // --no-default-package-path
};

// Adds the package path to `ws` in search order (before ws.load()).
void addPackagePath(Workspace& ws, const PackagePathOptions& options,
                    const std::vector<std::filesystem::path>& extraRoots);

}  // namespace scc::resolve
