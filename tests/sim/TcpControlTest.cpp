// The simulated TCPControlUnit: pose control reaches poses the arms can take (known from their
// forward kinematics at other joint angles) within tolerance on the YouBot, the ARMAR and the
// iCub; velocity control moves the TCP at the commanded velocity; bad chains fail at once. And
// the ForceTorqueObserver: the iCub's wrist sensor feels its hand pressed on the table.
#include <Eigen/Geometry>

#include "SimTestSupport.h"
#include "scc/sim/units/SimForceTorqueObserver.h"
#include "scc/sim/units/SimKinematicUnit.h"
#include "scc/sim/units/SimTCPControlUnit.h"

namespace scc::sim {
namespace {

std::shared_ptr<const RobotModel> load(const std::string& robot) {
  auto m = RobotModel::load(test::robotsDir() + "/" + robot + ".urdf");
  if (!m) throw std::runtime_error(m.error().message);
  return std::make_shared<const RobotModel>(std::move(*m));
}

struct Rig {
  explicit Rig(const std::string& robot, const JointValues& initial = {}) {
    world.addRobot(load(robot), Eigen::Matrix4f::Identity(), initial);
    joints = std::make_shared<SimKinematicUnit>(world);
    tcp = std::make_unique<SimTCPControlUnit>(world, joints);
  }
  // Steps until the chain's pose command is done or `seconds` of simulated time passed.
  double settle(const std::string& chain, double seconds) {
    const double start = world.time();
    while (tcp->isMoving(chain) && world.time() - start < seconds)
      world.step(10);
    return world.time() - start;
  }
  World world;
  std::shared_ptr<SimKinematicUnit> joints;
  std::unique_ptr<SimTCPControlUnit> tcp;
};

float angleBetween(const Eigen::Matrix4f& a, const Eigen::Matrix4f& b) {
  return Eigen::AngleAxisf(
             Eigen::Matrix3f(a.topLeftCorner<3, 3>() * b.topLeftCorner<3, 3>().transpose()))
      .angle();
}

float distance(const Eigen::Matrix4f& a, const Eigen::Matrix4f& b) {
  return (a.topRightCorner<3, 1>() - b.topRightCorner<3, 1>()).norm();
}

struct PoseCase {
  std::string robot, chain, tcp;
  JointValues initial, target;  // the target pose is the TCP's at these angles
  bool orientation;
};

class TcpPose : public ::testing::TestWithParam<PoseCase> {};

TEST_P(TcpPose, ReachesAReachablePoseWithinTolerance) {
  const PoseCase& c = GetParam();
  Rig rig(c.robot, c.initial);
  rig.world.step(10);
  const Eigen::Matrix4f target = rig.world.robot()->framePose(c.tcp, c.target);
  const Eigen::Matrix4f start = rig.tcp->tcpPose(c.chain);
  ASSERT_GT(distance(start, target), 50.0f) << "the case should move the arm";
  rig.tcp->moveTCPTo(c.chain, target, c.orientation);
  EXPECT_TRUE(rig.tcp->isMoving(c.chain));
  const double took = rig.settle(c.chain, 8.0);
  EXPECT_FALSE(rig.tcp->isMoving(c.chain)) << "not there after " << took << " s";
  const Eigen::Matrix4f reached = rig.tcp->tcpPose(c.chain);
  EXPECT_LT(distance(reached, target), 1.5f);
  if (c.orientation) {
    EXPECT_LT(angleBetween(reached, target), 0.01f);
  }
  // Reached: the joints hold (position mode), the TCP stays.
  rig.world.step(500);
  EXPECT_LT(distance(rig.tcp->tcpPose(c.chain), target), 2.0f);
}

INSTANTIATE_TEST_SUITE_P(Robots, TcpPose,
                         ::testing::Values(PoseCase{"youbot",
                                                    "Arm",
                                                    "TCP",
                                                    {{"arm_joint_3", 0.3f}, {"arm_joint_4", 0.3f}},
                                                    {{"arm_joint_1", 0.4f},
                                                     {"arm_joint_2", 0.5f},
                                                     {"arm_joint_3", 0.7f},
                                                     {"arm_joint_4", 0.6f}},
                                                    false},
                                           PoseCase{"armar",
                                                    "RightArm",
                                                    "TCP R",
                                                    {},
                                                    {{"Shoulder 1 R", -0.6f},
                                                     {"Shoulder 2 R", -0.3f},
                                                     {"Upperarm R", 0.3f},
                                                     {"Elbow R", -0.9f},
                                                     {"Wrist 1 R", 0.2f}},
                                                    true},
                                           PoseCase{"icub",
                                                    "LeftArm",
                                                    "TCP L",
                                                    {{"l_elbow", -0.3f}},
                                                    {{"l_shoulder_pitch", -0.7f},
                                                     {"l_shoulder_roll", 0.4f},
                                                     {"l_elbow", -1.0f},
                                                     {"l_wrist_pitch", -0.2f}},
                                                    true}),
                         [](const auto& p) { return p.param.robot; });

TEST(TcpControl, VelocityModeMovesTheTcpAtTheCommandedVelocity) {
  Rig rig("armar", {{"Shoulder 1 R", -0.6f}, {"Elbow R", -0.9f}});
  rig.world.step(10);
  const Eigen::Matrix4f start = rig.tcp->tcpPose("RightArm");
  rig.tcp->setTCPVelocity("RightArm", {0, 0, 50}, Eigen::Vector3f::Zero());
  rig.world.step(1000);
  rig.tcp->stop("RightArm");
  EXPECT_FALSE(rig.tcp->isMoving("RightArm"));
  const Eigen::Matrix4f end = rig.tcp->tcpPose("RightArm");
  const Eigen::Vector3f moved = end.topRightCorner<3, 1>() - start.topRightCorner<3, 1>();
  EXPECT_NEAR(moved.z(), 50.0f, 5.0f);
  EXPECT_LT(moved.head<2>().norm(), 5.0f);
  EXPECT_LT(angleBetween(start, end), 0.02f);
}

TEST(TcpControl, AnUnknownChainFailsAtOnceNamingTheKnownOnes) {
  Rig rig("youbot");
  try {
    rig.tcp->moveTCPTo("LeftArm", Eigen::Matrix4f::Identity(), true);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("no kinematic chain 'LeftArm' (it has Arm)"),
              std::string::npos)
        << e.what();
  }
}

TEST(TcpControl, AnUnreachablePoseIsNotReportedAsReached) {
  Rig rig("youbot");
  Eigen::Matrix4f far = Eigen::Matrix4f::Identity();
  far.topRightCorner<3, 1>() = Eigen::Vector3f(2000, 0, 300);
  rig.tcp->moveTCPTo("Arm", far, false);
  rig.settle("Arm", 3.0);
  EXPECT_TRUE(rig.tcp->isMoving("Arm"));  // still trying; MoveTCP's timeout ends it
  EXPECT_GT(distance(rig.tcp->tcpPose("Arm"), far), 1000.0f);
  // No joint runs away: DLS keeps the joints within their velocity limits near the singularity.
  const Snapshot s = rig.world.snapshot();
  for (const std::string& joint : rig.world.robot()->chainJointNames("Arm"))
    EXPECT_LT(std::abs(s.jointVelocity(joint)), 1.6f) << joint;
}

TEST(ForceTorque, TheIcubsWristSensorFeelsItsHandPressedOnTheTable) {
  Rig rig("icub", {{"r_elbow", -0.3f}});
  rig.world.addTable("table", {300, 800, 600}, test::at(350, 0, 300));
  SimForceTorqueObserver observer(rig.world, "ForceTorqueObserver", 10);
  rig.world.step(500);
  const Eigen::Vector3f rest = observer.force("FT R");
  EXPECT_NEAR(rest.norm(), 0.37f * 9.81f, 0.5f);  // the hand's weight
  // Over the table, then down onto it.
  Eigen::Matrix4f above = rig.tcp->tcpPose("RightArm");
  for (const Eigen::Vector3f& p :
       {Eigen::Vector3f(120, -200, 700), Eigen::Vector3f(300, -220, 650)}) {
    above.topRightCorner<3, 1>() = p;
    rig.tcp->moveTCPTo("RightArm", above, false);
    rig.settle("RightArm", 5.0);
    ASSERT_FALSE(rig.tcp->isMoving("RightArm"));
  }
  const Eigen::Vector3f free = observer.force("FT R");
  rig.tcp->setTCPVelocity("RightArm", {0, 0, -40}, Eigen::Vector3f::Zero());
  rig.world.step(1500);
  const Eigen::Vector3f pressed = observer.force("FT R");
  EXPECT_GT((pressed - free).norm(), 3.0f)
      << "free " << free.transpose() << ", pressed " << pressed.transpose();
  // The same value is the observer's datafield (Vector3), for conditions.
  const auto field = observer.getDatafield("forces", "FT R");
  ASSERT_TRUE(field.has_value());
  EXPECT_THROW((void)observer.force("FT X"), std::invalid_argument);
}

}  // namespace
}  // namespace scc::sim
