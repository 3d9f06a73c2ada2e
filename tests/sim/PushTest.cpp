// External pushes (World::setExternalForce and the scene's "pushes"): a pushed cube slides along
// the push and stops when it ends; a push on a robot link moves an arm that is not held; a
// scripted push acts only in its time window; unknown bodies and bad windows are named errors.
#include <fstream>

#include "SimTestSupport.h"
#include "scc/sim/units/PushScript.h"
#include "scc/sim/units/SimSession.h"

namespace scc::sim {
namespace {

float cubeX(const World& w) {
  return (*w.snapshot().objectPose("cube"))(0, 3);
}

TEST(Push, ACubeSlidesAlongThePushAndStopsWhenItEnds) {
  auto w = test::tableWorld();
  w->step(300);  // settled on the table
  const float start = cubeX(*w);
  // 1.5 N against 0.1 kg * 9.81 * friction 1 = 0.98 N of friction: it slides (+x, off the arm),
  // some 40 mm, and stays on the table.
  w->setExternalForce("cube", {1.5f, 0, 0});
  w->step(100);
  const float pushed = cubeX(*w);
  EXPECT_GT(pushed - start, 15.0f) << "the push moved the cube";
  w->setExternalForce("cube", Eigen::Vector3f::Zero());
  w->step(200);  // friction stops it
  const float stopped = cubeX(*w);
  w->step(300);
  EXPECT_NEAR(cubeX(*w), stopped, 0.5f) << "no push, no motion";
}

TEST(Push, APushOnALinkMovesAJointInTorqueMode) {
  auto w = test::tableWorld();
  w->setJointTorques({{"arm_joint_1", 0.0f}});  // free to turn about the vertical axis
  w->step(100);
  const float before = w->snapshot().jointAngle("arm_joint_1");
  w->setExternalForce("gripper_palm", {0, 5, 0});  // sideways on the hand: turns joint 1
  w->step(300);
  EXPECT_GT(std::abs(w->snapshot().jointAngle("arm_joint_1") - before), 0.05f);
}

TEST(Push, UnknownBodiesAreNamed) {
  auto w = test::tableWorld();
  try {
    w->setExternalForce("hand9", {1, 0, 0});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no robot link or object 'hand9'"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(PushScript(*w, {ScenePush{"hand9", {1, 0, 0}, 0.1, 0.2}}), std::invalid_argument);
}

TEST(Push, AScriptedPushActsOnlyInItsTimeWindow) {
  auto w = test::tableWorld();
  PushScript script(*w, {ScenePush{"cube", {1.5f, 0, 0}, 0.3, 0.4}});
  w->step(299);
  const float before = cubeX(*w);
  EXPECT_NEAR(before, 390.0f, 2.0f) << "not pushed before its time";
  w->step(101);
  const float during = cubeX(*w);
  EXPECT_GT(during - before, 15.0f);
  w->step(300);
  const float after = cubeX(*w);
  w->step(300);
  EXPECT_NEAR(cubeX(*w), after, 0.5f) << "the push ended at 0.4 s";
}

TEST(Push, SceneFilesScriptPushesAndNameTheirErrors) {
  const std::string path = ::testing::TempDir() + "/push.scene.json";
  const auto write = [&](const std::string& pushes) {
    std::ofstream out(path);
    out << R"({"robot": ")" << test::robotsDir()
        << R"(/youbot.urdf", "boxes": [{"name": "cube", "size": [40, 40, 40], "mass": 0.1,)"
        << R"( "pose": {"xyz": [600, 0, 20]}}], "pushes": )" << pushes << "}";
  };
  write(R"([{"body": "cube", "force": [1.5, 0, 0], "from": 0.2, "until": 0.3}])");
  auto scene = Scene::load(path);
  ASSERT_TRUE(scene) << scene.error().message;
  ASSERT_EQ(scene->pushes.size(), 1U);
  EXPECT_EQ(scene->pushes[0].body, "cube");
  EXPECT_EQ(scene->pushes[0].force, Eigen::Vector3f(1.5f, 0, 0));
  auto session = SimSession::open(*scene, Simulation::kMaxSpeed);
  ASSERT_TRUE(session) << session.error().message;
  (*session)->world().step(1000);
  EXPECT_GT((*(*session)->world().snapshot().objectPose("cube"))(0, 3), 615.0f)
      << "scc run --scene plays the push";

  write(R"([{"body": "cube", "force": [3, 0, 0], "from": 0.6, "until": 0.2}])");
  auto backwards = Scene::load(path);
  ASSERT_FALSE(backwards);
  EXPECT_NE(backwards.error().message.find(path + ": pushes[0]: \"until\" must be later"),
            std::string::npos)
      << backwards.error().message;
  write(R"([{"body": "crate", "force": [3, 0, 0], "from": 0.1, "until": 0.2}])");
  auto unknown = Scene::load(path);
  ASSERT_TRUE(unknown);
  auto failed = SimSession::open(*unknown, Simulation::kMaxSpeed);
  ASSERT_FALSE(failed);
  EXPECT_NE(failed.error().message.find("no robot link or box 'crate'"), std::string::npos)
      << failed.error().message;
}

}  // namespace
}  // namespace scc::sim
