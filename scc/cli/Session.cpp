#include "scc/cli/Session.h"

#include <unistd.h>

#include <cstdlib>
#include <iostream>

#include "scc/support/DiagnosticPrinter.h"
#include "scc/support/Paths.h"

namespace scc::cli {

Session::Session(const DiagnosticOptions& options) : options_(options) { diags.setWarningsAsErrors(options.werror); }

void Session::setUpPackagePath(const PackagePathOptions& options, const std::vector<std::filesystem::path>& extraRoots) {
  for (const std::string& p : options.packagePath) workspace.addSearchRoot(p);
  for (const auto& p : splitPathList(std::getenv("SCC_PACKAGE_PATH"))) workspace.addSearchRoot(p);
  for (const auto& p : extraRoots) workspace.addSearchRoot(p);
  if (!options.noDefaultPackagePath) {
    for (const auto& p : defaultPackagePath()) workspace.addSearchRoot(p);
  }
}

int Session::finish() {
  if (options_.format == "json") {
    printJson(std::cout, diags);
  } else if (options_.format == "sarif") {
    printSarif(std::cout, diags, SCC_VERSION);
  } else {
    TextOptions text;
    text.caret = !options_.noCaret;
    text.color = options_.color == "always" || (options_.color == "auto" && isatty(STDERR_FILENO) != 0 &&
                                                std::getenv("NO_COLOR") == nullptr);
    printText(std::cerr, diags, text);
  }
  return diags.hasErrors() ? kExitDiagnostics : kExitOk;
}

}  // namespace scc::cli
