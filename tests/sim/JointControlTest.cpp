// Joint motors of the simulated robot: position targets are reached, limits hold in position and
// velocity mode, and an unknown joint is an error that names it.
#include <cmath>

#include "SimTestSupport.h"

namespace scc::sim {
namespace {

TEST(JointControl, PositionTargetIsReachedWithinTolerance) {
  World w;
  w.addRobot(test::youbot());
  w.setJointTargets({{"arm_joint_2", 0.5f}, {"arm_joint_1", -1.0f}});
  w.step(2000);  // 2 s at 1 kHz; the joints are limited to 1.5 rad/s
  const Snapshot s = w.snapshot();
  EXPECT_NEAR(s.jointAngle("arm_joint_2"), 0.5f, 0.01f);
  EXPECT_NEAR(s.jointAngle("arm_joint_1"), -1.0f, 0.01f);
  EXPECT_DOUBLE_EQ(s.time, 2.0);
  w.step(300);  // and stays there: settled, not passing through
  EXPECT_NEAR(w.snapshot().jointAngle("arm_joint_2"), 0.5f, 0.01f);
  EXPECT_NEAR(w.snapshot().jointAngle("arm_joint_1"), -1.0f, 0.01f);
}

TEST(JointControl, ThePositionIsNotReachedFasterThanTheVelocityLimit) {
  World w;
  w.addRobot(test::youbot());
  w.setJointTargets({{"arm_joint_1", 1.5f}});  // 1.5 rad at 1.5 rad/s: at least one second
  w.step(500);
  EXPECT_LT(w.snapshot().jointAngle("arm_joint_1"), 0.8f);
}

TEST(JointControl, PositionLimitsHold) {
  World w;
  w.addRobot(test::youbot());
  w.setJointTargets({{"arm_joint_2", 3.0f}});  // the limit is 1.5
  w.step(3000);
  const float q = w.snapshot().jointAngle("arm_joint_2");
  EXPECT_LE(q, 1.5f + 0.01f);
  EXPECT_GT(q, 1.45f) << "driven to the limit";
}

TEST(JointControl, VelocityModeStopsAtTheLimit) {
  World w;
  w.addRobot(test::youbot());
  w.setJointVelocities({{"arm_joint_3", 1.0f}});  // limit 2.5 rad
  w.step(4000);
  const Snapshot s = w.snapshot();
  EXPECT_LE(s.jointAngle("arm_joint_3"), 2.5f + 0.02f);
  EXPECT_GT(s.jointAngle("arm_joint_3"), 2.3f);
  EXPECT_EQ(s.jointModes[std::size_t(s.layout->jointIndex.at("arm_joint_3"))], JointMode::Velocity);
}

TEST(JointControl, PrismaticFingersMoveInMillimetres) {
  World w;
  w.addRobot(test::youbot());
  w.openHand("Gripper");
  w.step(1500);  // 30 mm at 50 mm/s
  EXPECT_NEAR(w.snapshot().jointAngle("gripper_finger_joint_l"), 30.0f, 0.5f);
  EXPECT_NEAR(w.snapshot().jointAngle("gripper_finger_joint_r"), 30.0f, 0.5f);
}

TEST(JointControl, UnknownJointIsAnErrorNamingIt) {
  World w;
  w.addRobot(test::youbot());
  try {
    w.setJointTargets({{"arm_joint_9", 0.1f}});
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'arm_joint_9'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("youbot"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace scc::sim
