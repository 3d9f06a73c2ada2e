#pragma once
// The layout the ArmarX editor saved in the state files, turned into Graphviz positions for
// `neato -n`: every substate's bounding square (left, top, boundingSquareSize, in the parent
// state's frame, y growing downward) and the support points of transitions. A nested state is
// drawn as the editor draws it, scaled into its substate's square with its own substates
// inside; Graphviz's y grows upward, so every y is flipped against the top state's height.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scc/dot/ChartTree.h"

namespace scc::dot {

struct Point {
  double x = 0;
  double y = 0;
};

// A node's place: its centre and size in points (1/72 inch), the font size of its label.
struct NodeBox {
  Point centre;
  double width = 0;
  double height = 0;
  double fontSize = 14;
};

struct EditorGeometry {
  NodeBox frame;                               // the top state itself
  std::map<std::string, NodeBox> nodes;        // by DOT id: every substate drawn, nested ones too
  std::map<std::string, Point> starts;         // by the level's startId
  std::map<const ChartLevel*, double> scales;  // of each level's coordinates (the top: 1)
  // The support points of transition `index` of a level's state (only where all are numbers).
  std::map<std::pair<const ChartLevel*, std::size_t>, std::vector<Point>> supportPoints;
};

// A number of the layout attributes as written ("575.449"); nullopt if it is none.
std::optional<double> layoutNumber(const std::string& text);

// The first substate drawn (nested ones included) whose left, top or boundingSquareSize is
// missing or not a number, as "'Sub' in state 'State'"; empty when every one has them.
std::string missingEditorLayout(const ChartLevel& top);

// The geometry of every node; call only when missingEditorLayout() is empty.
EditorGeometry layOutAsEditor(const ChartLevel& top);

}  // namespace scc::dot
