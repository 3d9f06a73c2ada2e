#pragma once
// Writing the clones: every file is checked before the first one is written, so that a clone
// that would overwrite a file or leave its destination writes nothing at all.
#include <vector>

#include "scc/clone/GroupCloner.h"
#include "scc/support/DiagnosticEngine.h"

namespace scc::clone {

// Reports SCC3002 for each file that exists already and SCC3003 for each file outside its
// clone's root. True if every file may be written.
bool checkOutputs(const std::vector<ClonedGroup>& clones, SourceManager& sources,
                  DiagnosticEngine& diags);

// Creates the folders and writes each file; a file that appeared since the check is not
// overwritten (SCC3002). Returns the number of files written.
std::size_t writeOutputs(const std::vector<ClonedGroup>& clones, SourceManager& sources,
                         DiagnosticEngine& diags);

}  // namespace scc::clone
