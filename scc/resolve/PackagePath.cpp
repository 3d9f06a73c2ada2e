#include "scc/resolve/PackagePath.h"

#include <cstdlib>

#include "scc/support/Paths.h"

namespace scc::resolve {

void addPackagePath(Workspace& ws, const PackagePathOptions& options,
                    const std::vector<std::filesystem::path>& extraRoots) {
  for (const std::string& p : options.packagePath)
    ws.addSearchRoot(p);
  for (const auto& p : splitPathList(std::getenv("SCC_PACKAGE_PATH")))
    ws.addSearchRoot(p);
  for (const auto& p : extraRoots)
    ws.addSearchRoot(p);
  if (!options.noDefaultPackagePath) {
    for (const auto& p : defaultPackagePath())
      ws.addSearchRoot(p);
  }
}

}  // namespace scc::resolve
