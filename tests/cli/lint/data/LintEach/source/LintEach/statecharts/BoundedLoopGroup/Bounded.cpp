#include "Bounded.h"

#include <array>
#include <map>
#include <string>

namespace BoundedLoopGroup {

namespace {
constexpr int kJoints = 7;
}  // namespace

void Bounded::onEnter() {
  int sum = 0;
  for (int joint = 0; joint < 3; ++joint)
    sum += joint;
  for (int joint = 0; joint < kJoints; ++joint)
    sum += joint;
  for (int joint = kJoints - 1; 0 <= joint; --joint)
    sum += joint;
  out.setresult(sum);
  emit<Done>();
}

void Bounded::onExit() {
  std::array<int, 3> gains{1, 2, 3};
  int sum = 0;
  for (std::size_t i = 0; i < gains.size(); ++i)
    sum += gains[i];
  // One pass over the joints of a command: as long as the data the state holds.
  const std::map<std::string, float> targets{{"elbow", 0.5f}, {"shoulder", 1.0f}};
  for (const auto& [joint, target] : targets)
    sum += static_cast<int>(joint.size() + target);
  out.setresult(sum);
}

}  // namespace BoundedLoopGroup
