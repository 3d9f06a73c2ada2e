#pragma once
// Internal to scc/io: helpers shared by the file readers.
#include <libxml/tree.h>

#include <string_view>

#include "scc/support/DiagnosticEngine.h"

namespace scc::io::detail {

// Reports SCC0004 unless the root element is <expected>.
bool expectRoot(const xmlNode* root, std::string_view expected, FileId file,
                const SourceManager& sources, DiagnosticEngine& diags);

}  // namespace scc::io::detail
