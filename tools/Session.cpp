#include "tools/Session.h"

#include <unistd.h>

#include <cstdlib>
#include <iostream>

#include "scc/support/DiagnosticPrinter.h"

namespace scc::tools {

Session::Session(const DiagnosticOptions& options) : options_(options) {
  diags.setWarningsAsErrors(options.werror);
}

void Session::setUpPackagePath(const PackagePathOptions& options,
                               const std::vector<std::filesystem::path>& extraRoots) {
  resolve::addPackagePath(workspace, options, extraRoots);
}

int Session::finish() {
  if (options_.format == "json") {
    printJson(std::cout, diags);
  } else if (options_.format == "sarif") {
    printSarif(std::cout, diags, SCC_VERSION);
  } else {
    TextOptions text;
    text.caret = !options_.noCaret;
    text.color =
        options_.color == "always" || (options_.color == "auto" && isatty(STDERR_FILENO) != 0 &&
                                       std::getenv("NO_COLOR") == nullptr);
    printText(std::cerr, diags, text);
  }
  return diags.hasErrors() ? kExitDiagnostics : kExitOk;
}

}  // namespace scc::tools
