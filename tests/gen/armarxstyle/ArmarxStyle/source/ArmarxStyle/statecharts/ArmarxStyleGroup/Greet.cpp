#include "Greet.h"

namespace ArmarxStyleGroup {

void Greet::onEnter() {
  const std::string name = in.getName();
  if (name == "?") {
    emitFailure();
    return;
  }
  if (name.empty()) {
    sendEvent(createEventEmpty());
    return;
  }
  out.setGreeting("Hello, " + name);
  emitSuccess();
}

}  // namespace ArmarxStyleGroup
