#include "CostlyEnter.h"

namespace LintGroup {

void CostlyEnter::onEnter() {
  int sum = 0;
  for (int joint = 0; joint < 3; ++joint) sum += joint;  // a small constant bound: fine
  for (int i = 0; i < in.getcount(); ++i) sum += i;
  while (sum > 1000) sum /= 2;
  out.setresult(sum);
  emit<Done>();
}

}  // namespace LintGroup
