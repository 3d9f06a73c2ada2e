#pragma once
// The canonical text of a statechart file (what `scc format` writes): the file read into the
// model and written back in the editor's style.
#include <optional>
#include <string>

#include "scc/support/DiagnosticEngine.h"

namespace scc::io {

// Canonical text of a state, group or profiles file. Nullopt (with diagnostics) if the file
// does not read, or holds something the canonical form would drop (XML comments, processing
// instructions): scc never loses what a user wrote.
std::optional<std::string> canonicalText(FileId file, const SourceManager& sources,
                                         DiagnosticEngine& diags);

}  // namespace scc::io
