#pragma once
// Writing statechart files in the ArmarX editor's style: UTF-8, LF, tab indentation, fixed
// element and attribute order, empty lists as <X/>, and a blank line at the end. Reading a
// file the editor wrote and writing it back gives the same bytes.
#include <string>

#include "scc/model/Group.h"
#include "scc/model/ProfileTree.h"
#include "scc/model/State.h"

namespace scc::io {

std::string writeState(const model::State& state);
std::string writeGroup(const model::Group& group);
std::string writeProfiles(const model::ProfileTree& tree);

}  // namespace scc::io
