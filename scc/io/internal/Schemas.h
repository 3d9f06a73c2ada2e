#pragma once
// Internal to scc/io: validation of a parsed document against scc's embedded XSDs.
#include <libxml/tree.h>

#include "scc/support/DiagnosticEngine.h"

namespace scc::io::detail {

enum class SchemaKind { Group, State, Profiles, Tests };

// Compiles every embedded schema now (each is compiled once per process, on first use).
void compileSchemas();

// Reports every schema violation as SCC0005 at its line; returns true if the document is valid.
bool validateSchema(xmlDoc* doc, SchemaKind kind, FileId file, const SourceManager& sources,
                    DiagnosticEngine& diags);

}  // namespace scc::io::detail
