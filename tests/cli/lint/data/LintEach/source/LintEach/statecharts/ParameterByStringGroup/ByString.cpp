#include "ByString.h"

namespace ParameterByStringGroup {

void ByString::onEnter() {
  int count = getInput<int>("count");
  if (isInputParameterSet("count")) setLocal("twice", 2 * count);
  setOutput("result", getLocal<int>("twice"));
  emit<Done>();
}

}  // namespace ParameterByStringGroup
