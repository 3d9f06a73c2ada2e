#pragma once
// What every subcommand sets up: sources, diagnostics, the workspace on the package path, and
// the printing of diagnostics in the format the user asked for.
#include <filesystem>
#include <vector>

#include "scc/resolve/Workspace.h"
#include "scc/support/DiagnosticEngine.h"
#include "tools/Commands.h"

namespace scc::tools {

class Session {
 public:
  explicit Session(const DiagnosticOptions& options);

  // Package path: --package-path, then SCC_PACKAGE_PATH, then `extraRoots`, then scc's own
  // packages (unless --no-default-package-path).
  void setUpPackagePath(const PackagePathOptions& options,
                        const std::vector<std::filesystem::path>& extraRoots);

  SourceManager sources;
  DiagnosticEngine diags{sources};
  resolve::Workspace workspace{sources, diags};

  // Prints the diagnostics; returns kExitDiagnostics if there are errors, else kExitOk.
  int finish();

 private:
  const DiagnosticOptions& options_;
};

}  // namespace scc::tools
