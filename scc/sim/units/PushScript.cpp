#include "scc/sim/units/PushScript.h"

#include <stdexcept>

namespace scc::sim {

PushScript::PushScript(World& world, std::vector<ScenePush> pushes)
    : world_(world), pushes_(std::move(pushes)), phases_(pushes_.size(), Phase::Waiting) {
  for (const ScenePush& p : pushes_)
    if (!world_.robot()->linkIndex(p.body) && !world_.hasObject(p.body))
      throw std::invalid_argument("pushes: no robot link or box '" + p.body + "'");
  if (!pushes_.empty()) callback_ = world_.onStep([this](const Snapshot& s) { update(s); });
}

PushScript::~PushScript() {
  if (callback_ != 0) world_.removeOnStep(callback_);
}

// A push applies from the step after the one that reached `from` (commands from a callback take
// effect at the next step), so it starts within one step of its time and lasts until - from.
// Overlapping pushes on one body add up.
void PushScript::update(const Snapshot& s) {
  const double half = world_.stepSize() / 2;  // step times are multiples of the step size
  for (std::size_t i = 0; i < pushes_.size(); ++i) {
    const Phase before = phases_[i];
    if (phases_[i] == Phase::Waiting && s.time + half >= pushes_[i].from)
      phases_[i] = Phase::Pushing;
    if (phases_[i] == Phase::Pushing && s.time + half >= pushes_[i].until) phases_[i] = Phase::Done;
    if (phases_[i] == before) continue;
    Eigen::Vector3f total = Eigen::Vector3f::Zero();
    for (std::size_t k = 0; k < pushes_.size(); ++k)
      if (phases_[k] == Phase::Pushing && pushes_[k].body == pushes_[i].body)
        total += pushes_[k].force;
    world_.setExternalForce(pushes_[i].body, total);
  }
}

}  // namespace scc::sim
