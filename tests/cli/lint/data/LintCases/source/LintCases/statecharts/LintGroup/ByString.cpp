#include "ByString.h"

namespace LintGroup {

void ByString::onEnter() {
  int count = getInput<int>("count");
  int typo = getInput<int>("cuont");
  out.setresult(count + typo);
  emit<Done>();
}

}  // namespace LintGroup
