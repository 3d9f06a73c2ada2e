#pragma once
// Finding the edits of clone's rewriting for many groups' files at once: the files are parsed
// on several threads, against a precompiled header of what they all include, and a header
// that some .cpp of its group includes is not parsed again on its own (its edits were found
// then). A file that does not compile with the precompiled header is parsed again without it,
// so that only speed depends on it.
#include <cstddef>
#include <map>
#include <vector>

#include "scc/tooling/ClangRunner.h"
#include "scc/tooling/GroupRenamer.h"
#include "scc/tooling/Tooling.h"

namespace scc::tooling {

struct JobEdits {
  RenameResult result;
  std::map<std::size_t, ParseFailure> failures;  // by index in job.files
};

// One JobEdits per job, in the same order.
std::vector<JobEdits> findEdits(const std::vector<RewriteJob>& jobs, const RewriteOptions& options);

}  // namespace scc::tooling
