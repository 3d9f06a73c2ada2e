// Every robot in examples/robots loads with its side file and stands still under gravity: its
// position controllers hold the initial angles (no link falls, nothing explodes).
#include <filesystem>

#include "SimTestSupport.h"
#include "sim_ode/units/Scene.h"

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

INSTANTIATE_TEST_SUITE_P(Robots, ShippedRobot, ::testing::Values("youbot", "armar"));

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
