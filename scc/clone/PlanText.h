#pragma once
// The plan of `scc clone` as the user reads it (--dry-run prints it, a real run too): one line
// per group saying what happens to it and why, and with --dry-run the files a clone would write.
#include <string>
#include <vector>

#include "scc/clone/ClonePlan.h"
#include "scc/clone/GroupCloner.h"

namespace scc::clone {

std::string planText(const ClonePlan& plan, const std::vector<ClonedGroup>& clones, bool withFiles);

}  // namespace scc::clone
