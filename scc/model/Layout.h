#pragma once
// Editor layout data. scc keeps it as written (the text of each number), so a round trip and
// a clone leave the editor's picture unchanged.
#include <string>
#include <vector>

#include "scc/support/SourceLocation.h"

namespace scc::model {

struct SubstateLayout {
  std::string left;
  std::string top;
  std::string boundingSquareSize;
};

struct SupportPoint {
  std::string posX;
  std::string posY;
  SourceLoc loc;
};

// An optional <SupportPoints> list: absent and empty are written differently.
struct SupportPoints {
  bool present = false;
  std::vector<SupportPoint> points;
};

}  // namespace scc::model
