// The robot components over the simulation: a condition on jointangles.* fires through the
// condition handler when the joint gets there, the hand unit reports the grasped object, the
// robot state's forward kinematics follows the joints, and the scene file's errors are named.
#include <atomic>
#include <fstream>
#include <thread>

#include "SimTestSupport.h"
#include "scc/model/ConditionExpression.h"
#include "scc/runtime/observers/LocalConditionHandler.h"
#include "scc/sim/units/SimSession.h"

namespace scc::sim {
namespace {

std::unique_ptr<SimSession> session() {
  auto scene = Scene::load(test::robotsDir() + "/youbot-table.scene.json");
  if (!scene) throw std::runtime_error(scene.error().message);
  auto s = SimSession::open(*scene, Simulation::kMaxSpeed);
  if (!s) throw std::runtime_error(s.error().message);
  return std::move(*s);
}

runtime::ConditionSpec spec(const std::string& expression) {
  auto term = model::parseConditionTerm(expression);
  if (!term) throw std::runtime_error(term.error().message);
  return runtime::ConditionSpec{0, expression, std::move(*term)};
}

template <typename T>
std::shared_ptr<T> component(SimSession& s) {
  return std::static_pointer_cast<T>(s.find("RobotAPIInterfaces.x", typeid(T)));
}

TEST(SimComponents, AConditionOnAJointAngleFiresWhenTheJointGetsThere) {
  auto s = session();
  std::atomic<int> fired{0};
  std::string error;
  const auto id = s->conditions().install(
      spec("KinematicUnitObserver.jointangles.arm_joint_1 larger(0.7)"), {}, [&] { ++fired; },
      error);
  ASSERT_NE(id, 0U) << error;
  EXPECT_EQ(fired.load(), 0);
  component<components::KinematicUnit>(*s)->setJointAngles({{"arm_joint_1", 1.0f}});
  s->start();
  ASSERT_TRUE(s->simulation().waitUntil(1.5, std::chrono::seconds(30)));
  s->stop();
  for (int i = 0; i < 500 && fired.load() == 0; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  EXPECT_EQ(fired.load(), 1) << "fires once, on becoming true";
  EXPECT_GT(component<components::KinematicUnitObserver>(*s)->jointAngles().at("arm_joint_1"),
            0.95f);
  s->conditions().remove(id);
}

TEST(SimComponents, UnknownDatafieldIsAClearError) {
  auto s = session();
  std::string error;
  EXPECT_EQ(
      s->conditions().install(
          spec("KinematicUnitObserver.jointangles.arm_joint_7 larger(0.7)"), {}, [] {}, error),
      0U);
  EXPECT_NE(error.find("jointangles.arm_joint_7"), std::string::npos) << error;
}

TEST(SimComponents, RobotStateFollowsTheJoints) {
  auto s = session();
  auto state = component<components::RobotStateComponent>(*s);
  const Eigen::Vector3f before = state->globalPose("TCP").topRightCorner<3, 1>();
  component<components::KinematicUnit>(*s)->setJointAngles({{"arm_joint_1", 1.0f}});
  s->world().step(1500);
  const Eigen::Vector3f after = state->globalPose("TCP").topRightCorner<3, 1>();
  EXPECT_GT(after.y() - before.y(), 20.0f) << "turning the first joint swings the TCP to +y";
  EXPECT_THROW((void)state->globalPose("nope"), std::out_of_range);
}

TEST(SimComponents, HandUnitReportsOpenClosedAndTheHeldObject) {
  auto s = session();
  auto hand = component<components::HandUnit>(*s);
  EXPECT_FALSE(hand->isOpen("Gripper")) << "starts closed (fingers at 0)";
  hand->open("Gripper");
  s->world().step(1000);
  EXPECT_TRUE(hand->isOpen("Gripper"));
  s->world().setJointTargets(test::armPose(0, 0.721f, 1.497f, 0.923f));
  s->world().step(3000);
  hand->close("Gripper");
  s->world().step(1000);
  EXPECT_TRUE(hand->isClosed("Gripper"));
  EXPECT_EQ(hand->heldObject("Gripper"), "cube");
  EXPECT_THROW(hand->open("Hand9"), std::invalid_argument);
}

TEST(SimComponents, SceneErrorsNameTheFileAndThePlace) {
  const std::string path = ::testing::TempDir() + "/bad.scene.json";
  {
    std::ofstream out(path);
    out << R"({"robot": ")" << test::robotsDir()
        << R"(/youbot.urdf", "boxes": [{"name": "b", "size": [1, 2]}]})";
  }
  auto scene = Scene::load(path);
  ASSERT_FALSE(scene);
  EXPECT_NE(scene.error().message.find(path + ": boxes[0].size: expected an array of 3 numbers"),
            std::string::npos)
      << scene.error().message;
  {
    std::ofstream out(path);
    out << R"({"robot": "youbot.urdf", "initialJoints": {"arm_joint_9": 0.1}})";
  }
  std::filesystem::copy_file(test::robotsDir() + "/youbot.urdf",
                             ::testing::TempDir() + "/youbot.urdf",
                             std::filesystem::copy_options::overwrite_existing);
  std::filesystem::copy_file(test::robotsDir() + "/youbot.robot.json",
                             ::testing::TempDir() + "/youbot.robot.json",
                             std::filesystem::copy_options::overwrite_existing);
  auto loaded = Scene::load(path);
  ASSERT_TRUE(loaded) << loaded.error().message;
  auto s = SimSession::open(*loaded, 1.0);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("'arm_joint_9'"), std::string::npos) << s.error().message;
  EXPECT_NE(s.error().message.find(path), std::string::npos) << s.error().message;
  {
    std::ofstream out(path);
    out << "{\n  \"robot\": \"youbot.urdf\",\n  \"seed\": ,\n}";
  }
  auto broken = Scene::load(path);
  ASSERT_FALSE(broken);
  EXPECT_NE(broken.error().message.find("line 3"), std::string::npos) << broken.error().message;
}

}  // namespace
}  // namespace scc::sim
