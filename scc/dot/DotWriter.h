#pragma once
// Graphviz DOT of one state (scc dot, scc-dot(1)): its substates, the initial transition, the
// transitions with their events and, on request, the parameter mappings and the states'
// parameters. Two layouts: Graphviz's own (`dot`: nested states are clusters), or the editor's
// saved one (`neato -n`: every node has its pos, nested states are boxes with their substates
// inside, as in the ArmarX editor).
#include <string>
#include <string_view>

#include "scc/dot/ChartTree.h"

namespace scc::dot {

enum class Layout { Graphviz, Editor };

struct DotOptions {
  Layout layout = Layout::Graphviz;
  bool params = false;  // mappings on edges, input and output names in the states' labels
};

// The DOT text. For Layout::Editor, missingEditorLayout(tree.top) must be empty.
std::string writeDot(const ChartTree& tree, const DotOptions& options);

// `text` as a DOT quoted string, for ids and labels alike: '"' and '\' escaped (so that no
// escString sequence such as \N or \l of a name is interpreted), a line break as \n.
std::string dotQuoted(std::string_view text);

}  // namespace scc::dot
