#pragma once
// The test files scc test is given: a file as it is, a folder searched recursively for files
// named *.sctest.xml; and their reading (schemas/test.xsd, scc-format(5), TEST FILES).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scc/model/StatechartTest.h"
#include "scc/support/DiagnosticEngine.h"

namespace scc::testing {

// The name every test file ends in, so that a folder search finds them among state files.
inline constexpr std::string_view kTestFileSuffix = ".sctest.xml";

// The files of `paths`, each once, in the order given (a folder's sorted). A path that does not
// exist is SCC0001, a folder without test files SCC5009. Hidden folders and build trees are
// not searched, as on the package path.
std::vector<std::string> findTestFiles(const std::vector<std::string>& paths,
                                       SourceManager& sources, DiagnosticEngine& diags);

// Reads and checks one against the schema; nullopt when it is not a test file (reported).
std::optional<model::StatechartTestFile> readTestFile(const std::string& path,
                                                      SourceManager& sources,
                                                      DiagnosticEngine& diags);

}  // namespace scc::testing
