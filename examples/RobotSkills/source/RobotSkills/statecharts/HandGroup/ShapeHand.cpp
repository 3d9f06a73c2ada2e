#include "ShapeHand.h"

#include <algorithm>

#include "HandWait.h"

namespace HandGroup {

void ShapeHand::onEnter() {
  auto unit = getHandUnit();
  const std::string hand = in.gethand(), shape = in.getshape();
  const auto shapes = unit->shapeNames(hand);  // an unknown hand throws
  if (shape != "Open" && shape != "Closed" &&
      std::find(shapes.begin(), shapes.end(), shape) == shapes.end()) {
    std::string known;
    for (const auto& s : shapes)
      known += (known.empty() ? "" : ", ") + s;
    fail("ShapeHand: hand '" + hand + "' has no shape '" + shape + "' (it has " + known + ")");
    return;
  }
  unit->setShape(hand, shape);
}

void ShapeHand::run() {
  auto unit = getHandUnit();
  const std::string hand = in.gethand(), shape = in.getshape();
  const auto settled = [&] { return shape == "Open" ? unit->isOpen(hand) : unit->isClosed(hand); };
  if (!waitForHand(in.gettimeoutMs(), settled, [this] { return isRunningTaskStopped(); })) {
    if (!isRunningTaskStopped())
      fail("ShapeHand: hand '" + hand + "' has not reached shape '" + shape + "' after " +
           std::to_string(in.gettimeoutMs()) + " ms");
    return;
  }
  out.setheldObject(unit->heldObject(hand));
  emit<Success>();
}

}  // namespace HandGroup
