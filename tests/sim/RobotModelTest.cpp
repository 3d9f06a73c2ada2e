// Robot models: the shipped robots load with their chains, TCPs and hands; broken files give
// errors that name the file and what is wrong.
#include <fstream>

#include "SimTestSupport.h"

namespace scc::sim {
namespace {

TEST(RobotModel, TheYouBotHasItsArmChainTcpAndGripper) {
  auto m = test::youbot();
  EXPECT_EQ(m->name(), "youbot");
  EXPECT_EQ(m->movableJoints().size(), 7U);
  EXPECT_EQ(m->chainJointNames("Arm"),
            (std::vector<std::string>{"arm_joint_1", "arm_joint_2", "arm_joint_3", "arm_joint_4",
                                      "arm_joint_5"}));
  EXPECT_EQ(m->platform().type, Platform::Type::Holonomic);
  ASSERT_EQ(m->hands().count("Gripper"), 1U);
  // Upright arm: the TCP straight above the first joint, at the sum of the link lengths (mm).
  const Eigen::Matrix4f tcp = m->framePose("TCP", JointValues{});
  EXPECT_NEAR(tcp(0, 3), 180.0f, 0.01f);
  EXPECT_NEAR(tcp(2, 3), 135 + 115 + 155 + 135 + 80 + 80, 0.01f);
}

TEST(RobotModel, FkAgreesWithThePlanarGeometryOfTheGraspPose) {
  // The pick-and-place grasp pose was computed by hand for the TCP at (390, 0, 125) pointing down.
  auto m = test::youbot();
  const Eigen::Matrix4f tcp = m->framePose("TCP", test::armPose(0, 0.721f, 1.497f, 0.923f));
  EXPECT_NEAR(tcp(0, 3), 390.0f, 2.0f);
  EXPECT_NEAR(tcp(2, 3), 125.0f, 2.0f);
  EXPECT_NEAR(tcp(2, 2), -1.0f, 0.01f) << "the TCP's z axis points down";
}

TEST(RobotModel, MalformedUrdfNamesTheFileAndLine) {
  auto r = RobotModel::fromStrings("<robot name='x'>\n<link name='a'>\n</robot>\n",
                                   R"({"name": "x"})", "broken.urdf");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message.rfind("broken.urdf:3: ", 0), 0U) << r.error().message;
}

TEST(RobotModel, BadJointNamesTheFileLineAndJoint) {
  const std::string urdf =
      "<robot name='x'>\n<link name='a'/>\n<link name='b'/>\n<joint name='j' type='revolute'>\n"
      "  <parent link='a'/><child link='b'/><axis xyz='0 0 1'/>\n"
      "  <limit lower='1' upper='0' effort='1' velocity='1'/>\n</joint>\n</robot>\n";
  auto r = RobotModel::fromStrings(urdf, R"({"name": "x"})", "bad.urdf");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message, "bad.urdf:4: joint 'j': lower limit above upper limit");
}

TEST(RobotModel, MissingSideFileIsNamed) {
  auto r = RobotModel::load(test::robotsDir() + "/youbot.urdf", "/nonexistent/youbot.robot.json");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("/nonexistent/youbot.robot.json"), std::string::npos)
      << r.error().message;
  EXPECT_NE(r.error().message.find("side file"), std::string::npos) << r.error().message;
}

TEST(RobotModel, UnknownJointInTheSideFileIsNamedWithItsPlace) {
  std::ifstream in(test::robotsDir() + "/youbot.urdf");
  const std::string urdf((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string side =
      R"({"name": "youbot", "hands": {"Gripper": {"fingers": ["gripper_finger_joint_x"],
      "open": {}, "closed": {}, "graspLink": "gripper_grasp", "graspRadius": 30}}})";
  auto r = RobotModel::fromStrings(urdf, side, "youbot.urdf", "youbot.robot.json");
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find(
                "youbot.robot.json: hands.Gripper.fingers[0]: no joint 'gripper_finger_joint_x'"),
            std::string::npos)
      << r.error().message;
}

}  // namespace
}  // namespace scc::sim
