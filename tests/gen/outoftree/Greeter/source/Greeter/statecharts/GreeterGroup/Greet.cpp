#include "Greet.h"

namespace GreeterGroup {

void Greet::onEnter() {
  out.setgreeting("Hello, " + in.getname() + "!");
  emit<Done>();
}

}  // namespace GreeterGroup
