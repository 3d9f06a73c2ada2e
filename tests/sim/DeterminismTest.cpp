// Same seed and the same commands at the same steps: the same trajectory, bit for bit, with
// contacts (the cube on the table) and a moving arm. Pacing (--sim-speed) must not matter.
#include <chrono>
#include <cstring>

#include "SimTestSupport.h"
#include "scc/sim/Simulation.h"

namespace scc::sim {
namespace {

std::vector<float> trajectory(std::uint32_t seed) {
  auto w = test::tableWorld(seed);
  std::vector<float> out;
  for (int step = 0; step < 1500; ++step) {
    if (step == 10) w->setJointTargets(test::armPose(0.4f, 0.6f, 1.2f, 1.2f));
    if (step == 700) w->setJointVelocities({{"arm_joint_1", -0.8f}});
    w->step();
    const Snapshot s = w->snapshot();
    out.insert(out.end(), s.jointAngles.begin(), s.jointAngles.end());
    const Eigen::Matrix4f cube = *s.objectPose("cube");
    out.insert(out.end(), cube.data(), cube.data() + 16);
  }
  return out;
}

TEST(Determinism, SameSeedSameTrajectory) {
  const auto a = trajectory(7), b = trajectory(7);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(float)), 0) << "trajectories differ";
}

TEST(Determinism, TheArmActuallyMovedInTheRecording) {
  // Guards the test above against comparing two still worlds.
  const auto a = trajectory(7);
  const std::size_t perStep = a.size() / 1500;
  EXPECT_GT(std::abs(a[a.size() - perStep] - a[0]), 0.2f) << "arm_joint_1 moved";
}

TEST(Determinism, SpeedDoesNotChangeTheOutcome) {
  // Commands from an onStep callback land on known steps: a run at max speed and one at 20x
  // real time end in the same state.
  auto run = [](double speed) {
    auto w = test::tableWorld(3);
    w->onStep([&w](const Snapshot& s) {
      if (s.step == 5) w->setJointTargets(test::armPose(-0.3f, 0.5f, 1.1f, 1.5f));
    });
    Simulation sim(*w, speed);
    sim.start();
    EXPECT_TRUE(sim.waitUntil(0.3, std::chrono::seconds(30)));
    sim.stop();
    return w->snapshot();
  };
  const Snapshot fast = run(Simulation::kMaxSpeed), paced = run(20.0);
  ASSERT_GE(fast.step, 300U);
  ASSERT_GE(paced.step, 300U);
  // Each run stopped at some step >= 300; replaying without a runner to that step must match.
  auto replay = [](std::uint64_t steps) {
    auto w = test::tableWorld(3);
    w->onStep([&w](const Snapshot& s) {
      if (s.step == 5) w->setJointTargets(test::armPose(-0.3f, 0.5f, 1.1f, 1.5f));
    });
    w->step(int(steps));
    return w->snapshot();
  };
  EXPECT_EQ(replay(fast.step).jointAngles, fast.jointAngles);
  EXPECT_EQ(replay(paced.step).jointAngles, paced.jointAngles);
}

}  // namespace
}  // namespace scc::sim
