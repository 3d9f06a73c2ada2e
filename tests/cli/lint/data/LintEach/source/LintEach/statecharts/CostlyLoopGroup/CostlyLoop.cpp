#include "CostlyLoop.h"

#include <vector>

namespace CostlyLoopGroup {

void CostlyLoop::onEnter() {
  int sum = 0;
  for (int i = 0; i < in.getcount(); ++i)
    sum += i;  // bound from an input
  for (int i = 0; i < 1000; ++i)
    sum += i;  // a constant, but not small
  while (sum > 1000)
    sum /= 2;
  out.setresult(sum);
  emit<Done>();
}

void CostlyLoop::onExit() {
  std::vector<std::vector<int>> rows(3, std::vector<int>(static_cast<std::size_t>(in.getcount())));
  int sum = 0;
  for (const std::vector<int>& row : rows) {  // a pass with a loop inside
    for (int v : row)
      sum += v;
  }
  out.setresult(sum);
}

void CostlyLoop::onBreak() {
  int n = in.getcount();
  do {
    --n;
  } while (n > 0);
}

}  // namespace CostlyLoopGroup
