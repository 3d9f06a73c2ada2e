// Grasp-attach: a hand closed on an object holds it, the object moves with the hand, and
// opening the hand puts it down.
#include "SimTestSupport.h"

namespace scc::sim {
namespace {

Eigen::Vector3f position(const Eigen::Matrix4f& p) {
  return p.topRightCorner<3, 1>();
}

struct Pick : ::testing::Test {
  void SetUp() override {
    w = test::tableWorld();
    w->openHand("Gripper");
    w->setJointTargets(test::armPose(0, 0.506f, 1.106f, 1.529f));  // above the cube
    w->step(2500);
    w->setJointTargets(test::armPose(0, 0.721f, 1.497f, 0.923f));  // the cube between the fingers
    w->step(2000);
  }
  Eigen::Vector3f tcp() const {
    const Snapshot s = w->snapshot();
    return position(w->robot()->framePose("TCP", s.jointAngleMap(), s.linkPose("base_link")));
  }
  std::unique_ptr<World> w;
};

TEST_F(Pick, TheOpenHandHoldsNothingAndTheCubeRestsOnTheTable) {
  const Snapshot s = w->snapshot();
  EXPECT_EQ(s.attachedObject("Gripper"), "");
  const Eigen::Vector3f cube = position(*s.objectPose("cube"));
  EXPECT_NEAR(cube.z(), 120.0f, 2.0f);
  EXPECT_LT((cube - Eigen::Vector3f(390, 0, 120)).norm(), 10.0f)
      << "the fingers did not push it away";
  EXPECT_LT((tcp() - cube).norm(), 15.0f) << "the grasp pose puts the TCP at the cube";
}

TEST_F(Pick, AClosedHandHoldsTheCubeAndItMovesWithTheHand) {
  w->closeHand("Gripper");
  w->step(1000);
  ASSERT_EQ(w->snapshot().attachedObject("Gripper"), "cube");
  EXPECT_TRUE(w->snapshot().hand("Gripper").closed);
  const Eigen::Vector3f offset = position(*w->snapshot().objectPose("cube")) - tcp();

  w->setJointTargets(test::armPose(-0.5f, 0.662f, 0.852f, 1.628f));  // lift and turn
  w->step(2500);
  const Eigen::Vector3f cube = position(*w->snapshot().objectPose("cube"));
  EXPECT_GT(cube.z(), 180.0f) << "lifted";
  EXPECT_LT(cube.y(), -80.0f) << "turned with the arm";
  EXPECT_LT((cube - tcp() - offset).norm(), 3.0f) << "rigidly with the hand";
  EXPECT_EQ(w->snapshot().attachedObject("Gripper"), "cube");
}

TEST_F(Pick, OpeningTheHandPutsTheCubeDown) {
  w->closeHand("Gripper");
  w->step(1000);
  w->setJointTargets(test::armPose(-0.5f, 0.830f, 1.283f, 1.029f));  // the place, on the table
  w->step(3000);
  w->openHand("Gripper");
  w->step(200);
  EXPECT_EQ(w->snapshot().attachedObject("Gripper"), "");
  w->setJointTargets(test::armPose(-0.5f, 0.662f, 0.852f, 1.628f));  // retreat
  w->step(2000);
  const Eigen::Vector3f cube = position(*w->snapshot().objectPose("cube"));
  // At radius 260 mm from the first joint (x = 150), turned by -0.5 rad, on the table.
  EXPECT_NEAR(cube.x(), 150 + 260 * std::cos(-0.5f), 15.0f);
  EXPECT_NEAR(cube.y(), 260 * std::sin(-0.5f), 15.0f);
  EXPECT_NEAR(cube.z(), 120.0f, 3.0f) << "resting on the table, not held up";
}

TEST(Grasp, ClosingOnNothingHoldsNothing) {
  auto w = test::tableWorld();
  w->closeHand("Gripper");
  w->step(1500);
  EXPECT_TRUE(w->snapshot().hand("Gripper").closed);
  EXPECT_EQ(w->snapshot().attachedObject("Gripper"), "");
}

}  // namespace
}  // namespace scc::sim
