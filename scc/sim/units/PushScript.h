#pragma once
// The scene's scripted pushes (Scene::pushes) played on a World: each push's force is switched on
// at its `from` time and off at its `until` time, from a step callback, so it lands on a known
// step whatever the --sim-speed (World.h: commands from onStep callbacks are deterministic).
#include <vector>

#include "scc/sim/World.h"
#include "scc/sim/units/Scene.h"

namespace scc::sim {

class PushScript {
 public:
  // Checks every push's body (a robot link or an object of the world; std::invalid_argument
  // naming it otherwise) and registers the step callback; the destructor removes it.
  PushScript(World& world, std::vector<ScenePush> pushes);
  ~PushScript();
  PushScript(const PushScript&) = delete;
  PushScript& operator=(const PushScript&) = delete;

 private:
  enum class Phase { Waiting, Pushing, Done };
  void update(const Snapshot& s);
  World& world_;
  std::vector<ScenePush> pushes_;
  std::vector<Phase> phases_;  // by push; the stepping thread's
  int callback_ = 0;
};

}  // namespace scc::sim
