#include "OpenHand.h"

#include "HandWait.h"

namespace HandGroup {

void OpenHand::onEnter() {
  getHandUnit()->open(in.gethand());
}

void OpenHand::run() {
  auto unit = getHandUnit();
  const std::string hand = in.gethand();
  if (waitForHand(
          in.gettimeoutMs(), [&] { return unit->isOpen(hand); },
          [this] { return isRunningTaskStopped(); })) {
    emit<Success>();
  } else if (!isRunningTaskStopped()) {
    fail("OpenHand: hand '" + hand + "' is not open after " + std::to_string(in.gettimeoutMs()) +
         " ms");
  }
}

}  // namespace HandGroup
