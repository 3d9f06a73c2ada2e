#pragma once
// Finding the edits of clone's rewriting for many groups' files at once: the .cpp files of a
// group that may share one translation unit (SharedUnitScan.h) are parsed as one, so that the
// group's generated headers are parsed once, not once per file; the others, and the files of a
// unit that does not compile, are parsed one by one. The parses run on several threads against
// a precompiled header of what every file includes, and a header that some .cpp of its group
// includes is not parsed again on its own (its edits were found then). A file that does not
// compile with the precompiled header is parsed again without it, so that only speed depends
// on it.
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include "scc/tooling/ClangRunner.h"
#include "scc/tooling/GroupRenamer.h"
#include "scc/tooling/Tooling.h"

namespace scc::tooling {

struct JobEdits {
  RenameResult result;
  std::map<std::size_t, ParseFailure> failures;  // by index in job.files
};

// One JobEdits per job, in the same order. `pchError` is why there is no precompiled header
// (empty if there is one, or none was asked for).
std::vector<JobEdits> findEdits(const std::vector<RewriteJob>& jobs, const RewriteOptions& options,
                                std::string& pchError);

}  // namespace scc::tooling
