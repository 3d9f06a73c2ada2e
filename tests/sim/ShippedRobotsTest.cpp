// Every robot in examples/robots loads with its side file and stands still under gravity: its
// position controllers hold the initial angles (no link falls, nothing explodes).
#include <algorithm>
#include <filesystem>

#include "SimTestSupport.h"
#include "scc/sim/units/Scene.h"

namespace scc::sim {
namespace {

class ShippedRobot : public ::testing::TestWithParam<std::string> {};

TEST_P(ShippedRobot, LoadsAndHoldsItsPose) {
  auto model = RobotModel::load(test::robotsDir() + "/" + GetParam() + ".urdf");
  ASSERT_TRUE(model) << model.error().message;
  EXPECT_TRUE(model->warnings().empty());
  World w;
  w.addRobot(*model);
  w.step(1000);
  const Snapshot s = w.snapshot();
  for (std::size_t i = 0; i < s.jointAngles.size(); ++i) {
    const Joint& j = model->joints()[std::size_t(*model->jointIndex(s.layout->joints[i]))];
    // Fingers rest on their joint stops, which ODE keeps a little soft (mm, not rad).
    const float tolerance = j.type == JointType::Prismatic ? 1.0f : 0.02f;
    EXPECT_NEAR(s.jointAngles[i], 0.0f, tolerance) << s.layout->joints[i];
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, ShippedRobot, ::testing::Values("youbot", "armar", "icub"));

TEST(ShippedRobots, TheArmarHasTwoSevenDofArmsTwoHandsAndAHead) {
  auto m = RobotModel::load(test::robotsDir() + "/armar.urdf");
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_EQ(m->chainJointNames("LeftArm").size(), 7U);
  EXPECT_EQ(m->chainJointNames("RightArm").size(), 7U);
  EXPECT_EQ(m->chainJointNames("HipLeftArm").front(), "Hip Pitch");
  EXPECT_EQ(m->hands().size(), 2U);
  ASSERT_TRUE(m->head().has_value());
  EXPECT_EQ(m->platform().type, Platform::Type::Holonomic);
  // Arms hanging: the left TCP below the left shoulder, at the sum of the arm's lengths (mm).
  const Eigen::Matrix4f tcp = m->framePose("TCP L", JointValues{});
  EXPECT_NEAR(tcp(1, 3), 250.0f, 0.01f);
  EXPECT_NEAR(tcp(2, 3), 900 + 450 - 300 - 270 - 110, 0.01f);
}

TEST(ShippedRobots, TheIcubHasATorsoTwoSevenDofArmsHandsFtSensorsAndAThreeDofNeck) {
  auto m = RobotModel::load(test::robotsDir() + "/icub.urdf");
  ASSERT_TRUE(m) << m.error().message;
  EXPECT_TRUE(m->warnings().empty());
  EXPECT_EQ(m->platform().type, Platform::Type::Fixed);
  EXPECT_EQ(m->chainJointNames("Torso").size(), 3U);
  EXPECT_EQ(m->chainJointNames("LeftArm").size(), 7U);
  EXPECT_EQ(m->chainJointNames("RightArm").size(), 7U);
  EXPECT_EQ(m->chainJointNames("TorsoRightArm").size(), 10U);
  EXPECT_EQ(m->chainJointNames("Head").size(), 3U);
  ASSERT_TRUE(m->head().has_value());
  ASSERT_EQ(m->hands().size(), 2U);
  EXPECT_EQ(m->hands().at("RightHand").fingerJoints.size(), 3U);
  EXPECT_EQ(m->hands().at("RightHand").shapes.count("Pinch"), 1U);
  EXPECT_EQ(m->hands().at("RightHand").shapes.count("Point"), 1U);
  EXPECT_EQ(m->forceTorqueSensors().size(), 2U);
  // Arms hanging: the right TCP below the right shoulder (stand 600 + shoulder 200 mm up, then
  // upper arm 152, forearm 137, wrist to TCP 100 mm down).
  const Eigen::Matrix4f tcp = m->framePose("TCP R", JointValues{});
  EXPECT_NEAR(tcp(1, 3), -110.0f, 0.01f);
  EXPECT_NEAR(tcp(2, 3), 600 + 200 - 152 - 137 - 100, 0.01f);
  // The side grasp of icub-table.scene.json: the TCP at the cube, the hand pointing forward.
  const Eigen::Matrix4f grasp = m->framePose(
      "TCP R", {{"r_shoulder_pitch", -0.319f}, {"r_elbow", -0.988f}, {"r_wrist_pitch", -0.264f}});
  EXPECT_NEAR(grasp(0, 3), 280.0f, 2.0f);
  EXPECT_NEAR(grasp(1, 3), -110.0f, 0.01f);
  EXPECT_NEAR(grasp(2, 3), 620.0f, 2.0f);
  EXPECT_NEAR(grasp(0, 2), -1.0f, 0.01f);  // the hand's z axis points back: its fingers forward
}

// The iCub at its table (icub-table.scene.json), with the scene's boxes or without.
void loadIcubAtTable(World& w, bool boxes) {
  auto scene = Scene::load(test::robotsDir() + "/icub-table.scene.json");
  ASSERT_TRUE(scene) << scene.error().message;
  auto m = RobotModel::load(scene->robot);
  ASSERT_TRUE(m) << m.error().message;
  w.addRobot(*m, scene->basePose, scene->initialJoints);
  for (const SceneBox& t : scene->tables)
    w.addTable(t.name, t.size, t.pose);
  if (!boxes) return;
  for (const SceneBox& b : scene->boxes)
    w.addBox(b.name, b.size, b.mass, b.pose);
}

TEST(ShippedRobots, TheIcubStandsStillAtItsTableAndItsWristSensorsFeelTheHands) {
  World w;
  ASSERT_NO_FATAL_FAILURE(loadIcubAtTable(w, true));
  w.step(1000);
  const Snapshot s = w.snapshot();
  // At rest each wrist sensor carries its hand (0.3 kg + fingers 0.07 kg): about 3.6 N.
  for (const char* sensor : {"FT L", "FT R"}) {
    const float f = s.forceTorqueReading(sensor).force.norm();
    EXPECT_NEAR(f, 0.37f * 9.81f, 0.5f) << sensor;
  }
  // The cube rests on the table (top at 600 mm).
  const auto cube = s.objectPose("cube");
  ASSERT_TRUE(cube.has_value());
  EXPECT_NEAR((*cube)(2, 3), 620.0f, 1.0f);
  EXPECT_NEAR(s.jointAngle("r_elbow"), -0.3f, 0.02f);
}

// Not one lucky step: every reading of a second at rest. Single steps of ODE's joint feedback
// jittered (fingers kicked off their stops, an unconverged solver): see WrenchFilter.h and World.h.
TEST(ShippedRobots, TheIcubsWristSensorsReadTheirHandsOnEveryStepAtRest) {
  World w;
  ASSERT_NO_FATAL_FAILURE(loadIcubAtTable(w, false));
  w.step(500);
  float low = 1e9f, high = 0;
  for (int i = 0; i < 1000; ++i) {
    w.step();
    const float f = w.snapshot().forceTorqueReading("FT R").force.norm();
    low = std::min(low, f);
    high = std::max(high, f);
  }
  EXPECT_NEAR(low, 0.37f * 9.81f, 0.5f);
  EXPECT_NEAR(high, 0.37f * 9.81f, 0.5f);
}

TEST(ShippedRobots, EverySceneNamesAShippedRobot) {
  for (const auto& entry : std::filesystem::directory_iterator(test::robotsDir())) {
    const std::string name = entry.path().filename().string();
    if (name.size() < 11 || name.substr(name.size() - 11) != ".scene.json") continue;
    SCOPED_TRACE(name);
    auto scene = Scene::load(entry.path());
    ASSERT_TRUE(scene) << scene.error().message;
    EXPECT_TRUE(std::filesystem::exists(scene->robot));
  }
}

}  // namespace
}  // namespace scc::sim
