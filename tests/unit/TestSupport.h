#pragma once
// Helpers shared by the unit tests: reading a file through SourceManager and collecting the
// diagnostics as "line:col: SCCnnnn" strings that tests can compare.
#include <filesystem>
#include <string>
#include <vector>

#include "scc/support/DiagnosticEngine.h"
#include "scc/support/SourceManager.h"

namespace scc::test {

struct Harness {
  SourceManager sources;
  DiagnosticEngine diags{sources};

  FileId add(const std::string& path, std::string text) {
    return sources.addFile(path, std::move(text));
  }

  // "3:5 SCC0002 message" for every diagnostic, in order.
  std::vector<std::string> list() const {
    std::vector<std::string> out;
    for (const Diagnostic* d : diags.sorted()) {
      out.push_back(std::to_string(d->loc.line) + ":" + std::to_string(d->loc.column) + " " +
                    std::string(ruleInfo(d->rule).id) + " " + d->message);
    }
    return out;
  }
  std::vector<std::string> ids() const {
    std::vector<std::string> out;
    for (const Diagnostic* d : diags.sorted())
      out.emplace_back(ruleInfo(d->rule).id);
    return out;
  }
};

#ifdef SCC_SAMPLES_DIR
// Every state and group file of the real ArmarX samples (defined only where they are).
inline std::vector<std::filesystem::path> sampleStatechartFiles() {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(SCC_SAMPLES_DIR)) {
    auto p = e.path();
    if (p.extension() == ".scgxml" ||
        (p.extension() == ".xml" && p.string().find("/statecharts/") != std::string::npos)) {
      out.push_back(p);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}
#endif

}  // namespace scc::test
