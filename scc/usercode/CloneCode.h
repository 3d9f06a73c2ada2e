#pragma once
// The files of a cloned group that are not statechart XML: C++ user code, rewritten with
// scc's libtooling library (names the code uses, not text that merely contains them), and
// other files, copied as they are.
#include <vector>

#include "scc/clone/ClonePlan.h"
#include "scc/clone/GroupCloner.h"
#include "scc/resolve/Workspace.h"

namespace scc::usercode {

// Fills the contents of every Code and Copy file of the clones; problems are reported in
// `ws`'s diagnostics.
// `threads`: how many C++ files are parsed at once.
void fillCodeAndCopies(const resolve::Workspace& ws, const clone::ClonePlan& plan,
                       std::vector<clone::ClonedGroup>& clones, unsigned threads);

}  // namespace scc::usercode
