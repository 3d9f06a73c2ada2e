// Resting boxes leave the solver (ODE's auto-disable, World.h "Objects"): a cube at rest on its
// table stays exactly where it is, and a push, or its table going away, moves it again.
#include "SimTestSupport.h"

namespace scc::sim {
namespace {

Eigen::Matrix4f cubePose(const World& w) {
  return *w.snapshot().objectPose("cube");
}

TEST(RestingObjects, ACubeAtRestOnItsTableDoesNotCreep) {
  // At 16 quickstep iterations (over-relaxation 1.3) a cube left in the solver creeps (0.012 mm
  // in these 5 s); at 30 it would not, and the test would pass without auto-disable.
  WorldOptions fewIterations;
  fewIterations.solverIterations = 16;
  fewIterations.overRelaxation = 1.3;
  auto w = test::tableWorld(1, fewIterations);
  w->step(1000);  // fallen the few mm onto the table, and at rest
  const Eigen::Matrix4f rest = cubePose(*w);
  EXPECT_NEAR(rest(2, 3), 120.0f, 1.0f);
  w->step(5000);
  EXPECT_EQ(cubePose(*w), rest) << "moved " << (cubePose(*w) - rest).topRightCorner<3, 1>().norm()
                                << " mm";
}

TEST(RestingObjects, APushWakesARestingCube) {
  auto w = test::tableWorld();
  w->step(1000);
  const float start = cubePose(*w)(0, 3);
  w->setExternalForce("cube", {1.5f, 0, 0});  // more than its 0.98 N of friction
  w->step(100);
  EXPECT_GT(cubePose(*w)(0, 3) - start, 15.0f);
}

TEST(RestingObjects, ACubeFallsWhenItsTableIsRemoved) {
  auto w = test::tableWorld();
  w->step(1000);
  w->removeObject("table");
  w->step(200);  // 0.2 s of free fall: 196 mm, less the floor at 20 mm below its centre
  EXPECT_NEAR(cubePose(*w)(2, 3), 20.0f, 1.0f);
}

TEST(RestingObjects, ACubeFallsWhenItsTableIsMovedAway) {
  auto w = test::tableWorld();
  w->step(1000);
  w->setObjectPose("table", test::at(520, 1000, 50));
  w->step(200);
  EXPECT_NEAR(cubePose(*w)(2, 3), 20.0f, 1.0f);
}

}  // namespace
}  // namespace scc::sim
