#include "CloseHand.h"

#include "HandWait.h"

namespace HandGroup {

void CloseHand::onEnter() {
  getHandUnit()->close(in.gethand());
}

void CloseHand::run() {
  auto unit = getHandUnit();
  const std::string hand = in.gethand();
  if (!waitForHand(
          in.gettimeoutMs(), [&] { return unit->isClosed(hand); },
          [this] { return isRunningTaskStopped(); })) {
    if (!isRunningTaskStopped())
      fail("CloseHand: hand '" + hand + "' has not closed after " +
           std::to_string(in.gettimeoutMs()) + " ms");
    return;
  }
  const std::string held = unit->heldObject(hand);
  if (held.empty() && in.getrequireObject()) {
    fail("CloseHand: hand '" + hand + "' closed on nothing");
    return;
  }
  out.setheldObject(held);
  emit<Success>();
}

}  // namespace HandGroup
