#pragma once
// Reading statechart files into the model. Every file goes through libxml2 (safe options: no
// network, no DTD, no entity expansion) and scc's XSD before the model is built; errors are
// reported to the DiagnosticEngine with file, line and column.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "scc/model/Group.h"
#include "scc/model/ProfileTree.h"
#include "scc/model/State.h"
#include "scc/model/StatechartTest.h"
#include "scc/support/DiagnosticEngine.h"

namespace scc::io {

// Initialises libxml2 and compiles the embedded schemas. The readers call it themselves; call
// it once before reading on several threads at the same time (each reader is then safe to run
// concurrently on different files).
void prepareReaders();

// Reads a file from disk into `sources`. On failure reports SCC0001 (at `from` when given, as
// the place that asked for the file) and returns nullopt.
std::optional<FileId> loadFile(const std::filesystem::path& path, SourceManager& sources,
                               DiagnosticEngine& diags, SourceLoc from = {});
// The same, except that a file that does not exist is not reported: `missing` says so, for a
// caller that reports it its own way (saves looking the path up first with isMissing).
std::optional<FileId> loadFile(const std::filesystem::path& path, SourceManager& sources,
                               DiagnosticEngine& diags, SourceLoc from, bool& missing);

// Parse + schema + model. Null when the file is not a valid state/group file.
std::shared_ptr<model::State> readState(FileId file, const SourceManager& sources,
                                        DiagnosticEngine& diags);
std::unique_ptr<model::Group> readGroup(FileId file, const SourceManager& sources,
                                        DiagnosticEngine& diags);
// Adds the file's profiles to `tree`; false on error.
bool readProfiles(FileId file, const SourceManager& sources, DiagnosticEngine& diags,
                  model::ProfileTree& tree);

// A test file of scc test (*.sctest.xml, schemas/test.xsd); nullopt when it is not one. An
// input or expectation given twice in a test is reported (SCC5007).
std::optional<model::StatechartTestFile> readTests(FileId file, const SourceManager& sources,
                                                   DiagnosticEngine& diags);

// The root element's name without reporting anything; nullopt if the text is not XML.
std::optional<std::string> rootElementName(FileId file, const SourceManager& sources);

}  // namespace scc::io
