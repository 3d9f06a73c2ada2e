// The robot components over Ice, each driven through the Ice-backed adapter that an offerer
// gets (IceComponentDirectory), against a simulated robot's components served by a
// ComponentServer. Server and client have communicators of their own, so every call crosses
// a real TCP connection on 127.0.0.1 (no collocation). The checks are made on the served
// components and the simulated world themselves: the hand closes, the platform arrives, the TCP
// reaches its target, and what the observers read back over Ice equals what they hold.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>

#include "OfferersFixture.h"
#include "scc/sim/units/SimSession.h"
#include "scc/wire/ComponentServer.h"
#include "scc/wire/IceComponents.h"
#include "scc/wire/LocalLocator.h"

namespace scc {
namespace {

using namespace std::chrono_literals;

// A simulated scene whose components are served over Ice, and a client's view of them.
class Served {
 public:
  explicit Served(const std::string& sceneFile) {
    auto scene = sim::Scene::load(std::string(SCC_EXAMPLES_DIR) + "/robots/" + sceneFile);
    if (!scene) throw std::runtime_error(scene.error().message);
    auto s = sim::SimSession::open(*scene, sim::Simulation::kMaxSpeed);
    if (!s) throw std::runtime_error(s.error().message);
    session_ = std::move(*s);
    server_ = wire::makeCommunicator();
    components_ =
        std::make_unique<wire::ComponentServer>(server_, *session_, wire::servedComponentNames({}));
    // The client finds each component by a direct proxy, as the locator would resolve it.
    std::map<std::string, std::string> names;
    for (const auto& proxy : components_->proxies()) {
      const std::string member = proxy->ice_getIdentity().name;
      names["RobotAPIInterfaces." + member] = server_->proxyToString(proxy);
    }
    client_ = wire::makeCommunicator();
    directory_ = std::make_unique<wire::IceComponentDirectory>(client_, names);
  }
  ~Served() {
    session_->stop();
    directory_.reset();
    client_->destroy();
    components_.reset();
    server_->destroy();
  }
  Served(const Served&) = delete;
  Served& operator=(const Served&) = delete;

  // The Ice-backed adapter for the catalogue member ("handUnit").
  template <typename T>
  std::shared_ptr<T> remote(const std::string& member) const {
    auto p =
        std::static_pointer_cast<T>(directory_->find("RobotAPIInterfaces." + member, typeid(T)));
    if (!p) throw std::runtime_error(member + " is not served");
    return p;
  }
  // The served component itself.
  template <typename T>
  std::shared_ptr<T> local() const {
    return std::static_pointer_cast<T>(session_->find("", typeid(T)));
  }
  sim::SimSession& session() { return *session_; }

 private:
  std::unique_ptr<sim::SimSession> session_;
  std::shared_ptr<Ice::Communicator> server_;
  std::unique_ptr<wire::ComponentServer> components_;
  std::shared_ptr<Ice::Communicator> client_;
  std::unique_ptr<wire::IceComponentDirectory> directory_;
};

float distance(const Eigen::Matrix4f& a, const Eigen::Matrix4f& b) {
  return (a.topRightCorner<3, 1>() - b.topRightCorner<3, 1>()).norm();
}

// Every datafield of `remote` reads back over Ice as `local` holds it (the simulation stopped).
void expectSameDatafields(const components::Observer& remote, const components::Observer& local) {
  EXPECT_EQ(remote.observerName(), local.observerName());
  ASSERT_EQ(remote.channels(), local.channels());
  std::size_t compared = 0;
  for (const std::string& channel : local.channels()) {
    ASSERT_EQ(remote.datafields(channel), local.datafields(channel)) << channel;
    for (const std::string& field : local.datafields(channel)) {
      std::optional<model::Value> mine = local.getDatafield(channel, field);
      std::optional<model::Value> theirs = remote.getDatafield(channel, field);
      ASSERT_TRUE(mine && theirs) << channel << "." << field;
      EXPECT_EQ(*theirs, *mine) << channel << "." << field;
      ++compared;
    }
  }
  EXPECT_GT(compared, 0U) << "the observer has datafields to compare";
  EXPECT_FALSE(remote.getDatafield("nosuchchannel", "x").has_value());
}

TEST(IceUnits, HandUnitOpensAndClosesTheServedHand) {
  Served s("youbot-table.scene.json");
  auto hand = s.remote<components::HandUnit>("handUnit");
  auto served = s.local<components::HandUnit>();
  EXPECT_EQ(hand->hands(), served->hands());
  EXPECT_EQ(hand->shapeNames("Gripper"), served->shapeNames("Gripper"));
  s.session().start();
  hand->open("Gripper");
  ASSERT_TRUE(test::eventually([&] { return served->isOpen("Gripper"); }, 20s));
  EXPECT_TRUE(hand->isOpen("Gripper"));
  hand->close("Gripper");
  ASSERT_TRUE(test::eventually([&] { return served->isClosed("Gripper"); }, 20s));
  EXPECT_TRUE(hand->isClosed("Gripper"));
  EXPECT_FALSE(hand->isOpen("Gripper"));
  EXPECT_EQ(hand->heldObject("Gripper"), served->heldObject("Gripper"));
  // Bad arguments stay std::invalid_argument across the wire.
  EXPECT_THROW(hand->setShape("Gripper", "NoSuchShape"), std::invalid_argument);
  EXPECT_THROW(hand->open("Hand9"), std::invalid_argument);
}

TEST(IceUnits, PlatformUnitMovesTheServedPlatformToThePose) {
  Served s("youbot-table.scene.json");
  auto platform = s.remote<components::PlatformUnit>("platformUnit");
  s.session().start();
  platform->moveTo(-300, 200, 0.5f, 5, 0.02f);
  ASSERT_TRUE(test::eventually(
      [&] {
        const sim::Snapshot snap = s.session().world().snapshot();
        return !snap.platformMoving && std::abs(snap.platform.x + 300) < 2 &&
               std::abs(snap.platform.y - 200) < 2;
      },
      30s))
      << "platform at " << s.session().world().snapshot().platform.x << ", "
      << s.session().world().snapshot().platform.y;
  EXPECT_NEAR(s.session().world().snapshot().platform.yaw, 0.5f, 0.01f);
  // A velocity command moves it, stop() ends it.
  platform->move(100, 0, 0);
  ASSERT_TRUE(test::eventually([&] { return s.session().world().snapshot().platformMoving; }, 10s));
  platform->stop();
  ASSERT_TRUE(
      test::eventually([&] { return !s.session().world().snapshot().platformMoving; }, 10s));
}

TEST(IceUnits, TCPControlUnitReachesTheTargetOnTheServedArm) {
  Served s("youbot-table.scene.json");
  auto tcp = s.remote<components::TCPControlUnit>("tcpControlUnit");
  auto served = s.local<components::TCPControlUnit>();
  EXPECT_EQ(tcp->chains(), served->chains());
  // A pose the arm can take: the TCP's at other joint angles (as in TcpControlTest).
  const Eigen::Matrix4f target =
      s.session().world().robot()->framePose("TCP", sim::JointValues{{"arm_joint_1", 0.4f},
                                                                     {"arm_joint_2", 0.5f},
                                                                     {"arm_joint_3", 0.7f},
                                                                     {"arm_joint_4", 0.6f}});
  ASSERT_GT(distance(served->tcpPose("Arm"), target), 50.0f) << "the case should move the arm";
  s.session().start();
  tcp->moveTCPTo("Arm", target, false);
  ASSERT_TRUE(test::eventually([&] { return !served->isMoving("Arm"); }, 30s));
  EXPECT_FALSE(tcp->isMoving("Arm"));
  EXPECT_LT(distance(served->tcpPose("Arm"), target), 1.5f);
  s.session().stop();
  EXPECT_EQ(tcp->tcpPose("Arm"), served->tcpPose("Arm")) << "a pose crosses exactly";
  EXPECT_THROW(tcp->moveTCPTo("NoArm", target, false), std::invalid_argument);
  EXPECT_THROW(tcp->stop("NoArm"), std::invalid_argument);
}

TEST(IceUnits, TCPControlUnitVelocityMovesTheServedTcp) {
  Served s("youbot-table.scene.json");
  auto tcp = s.remote<components::TCPControlUnit>("tcpControlUnit");
  auto served = s.local<components::TCPControlUnit>();
  const Eigen::Matrix4f before = served->tcpPose("Arm");
  s.session().start();
  tcp->setTCPVelocity("Arm", Eigen::Vector3f(0, 0, 40), Eigen::Vector3f::Zero());
  ASSERT_TRUE(
      test::eventually([&] { return served->tcpPose("Arm")(2, 3) - before(2, 3) > 15; }, 20s));
  tcp->stop("Arm");
  EXPECT_FALSE(served->isMoving("Arm"));
}

TEST(IceUnits, RobotStateComponentReadsBackTheServedKinematics) {
  Served s("youbot-table.scene.json");
  auto state = s.remote<components::RobotStateComponent>("robotStateComponent");
  auto served = s.local<components::RobotStateComponent>();
  s.remote<components::KinematicUnit>("kinematicUnit")->setJointAngles({{"arm_joint_1", 0.8f}});
  s.session().start();
  ASSERT_TRUE(
      test::eventually([&] { return state->jointAngles().at("arm_joint_1") > 0.75f; }, 20s));
  s.session().stop();
  EXPECT_EQ(state->robotName(), served->robotName());
  EXPECT_EQ(state->rootFrame(), served->rootFrame());
  EXPECT_EQ(state->frames(), served->frames());
  EXPECT_EQ(state->jointAngles(), served->jointAngles());
  for (const std::string& frame : served->frames())
    EXPECT_EQ(state->globalPose(frame), served->globalPose(frame)) << frame;
  EXPECT_THROW((void)state->globalPose("nope"), std::out_of_range);
}

TEST(IceUnits, KinematicUnitObserverDatafieldsEqualTheServedObserver) {
  Served s("youbot-table.scene.json");
  auto observer = s.remote<components::KinematicUnitObserver>("kinematicUnitObserver");
  auto served = s.local<components::KinematicUnitObserver>();
  s.remote<components::KinematicUnit>("kinematicUnit")->setJointAngles({{"arm_joint_2", 0.6f}});
  s.session().start();
  // The datafield follows the joint that the remote command moved.
  ASSERT_TRUE(test::eventually(
      [&] {
        auto v = observer->getDatafield("jointangles", "arm_joint_2");
        return v && v->get<float>() && *v->get<float>() > 0.55f;
      },
      20s));
  s.session().stop();
  expectSameDatafields(*observer, *served);
  EXPECT_EQ(observer->jointAngles(), served->jointAngles());
  EXPECT_EQ(observer->jointVelocities(), served->jointVelocities());
  EXPECT_EQ(observer->jointTorques(), served->jointTorques());
}

TEST(IceUnits, ForceTorqueObserverReadsEqualTheServedObserver) {
  Served s("icub-table.scene.json");
  auto observer = s.remote<components::ForceTorqueObserver>("forceTorqueObserver");
  auto served = s.local<components::ForceTorqueObserver>();
  s.session().start();
  ASSERT_TRUE(s.session().simulation().waitUntil(0.5, 30s));
  s.session().stop();
  // The hanging hand's weight: a reading that is not zero, so equality means something.
  EXPECT_GT(served->force("FT R").norm(), 0.1f);
  for (const char* sensor : {"FT L", "FT R"}) {
    EXPECT_EQ(observer->force(sensor), served->force(sensor)) << sensor;
    EXPECT_EQ(observer->torque(sensor), served->torque(sensor)) << sensor;
  }
  expectSameDatafields(*observer, *served);
  EXPECT_THROW((void)observer->force("FT X"), std::invalid_argument);
}

TEST(IceUnits, ObjectMemoryObserverPosesEqualTheServedObserver) {
  Served s("youbot-table.scene.json");
  auto observer = s.remote<components::ObjectMemoryObserver>("objectMemoryObserver");
  auto served = s.local<components::ObjectMemoryObserver>();
  s.session().start();
  ASSERT_TRUE(s.session().simulation().waitUntil(0.3, 30s));
  s.session().stop();
  EXPECT_EQ(observer->objects(), served->objects());
  ASSERT_TRUE(served->objectPose("cube").has_value());
  EXPECT_EQ(observer->objectPose("cube"), served->objectPose("cube"));
  EXPECT_FALSE(observer->objectPose("nosuchobject").has_value());
  expectSameDatafields(*observer, *served);
}

TEST(IceUnits, OnlyTheComponentsTheRobotHasAreServed) {
  Served s("icub-table.scene.json");  // on a fixed stand: no platform
  EXPECT_THROW((void)s.remote<components::PlatformUnit>("platformUnit"), std::runtime_error);
  EXPECT_NO_THROW((void)s.remote<components::HandUnit>("handUnit"));
}

// The wiring of scc run --sim-offerers: the components are well-known objects of a locator,
// served also under the name a group's configuration gives them, and the group's directory
// finds them by that name through the locator.
TEST(IceUnits, AGroupFindsItsHandUnderTheNameItsConfigurationGives) {
  auto scene = sim::Scene::load(std::string(SCC_EXAMPLES_DIR) + "/robots/youbot-table.scene.json");
  ASSERT_TRUE(scene) << scene.error().message;
  auto session = sim::SimSession::open(*scene, sim::Simulation::kMaxSpeed);
  ASSERT_TRUE(session) << session.error().message;
  runtime::GroupRuntime group;
  group.name = "HandGroup";
  group.proxies = {"RobotAPIInterfaces.handUnit"};
  group.properties = {{"ArmarX.HandGroupRemoteStateOfferer.HandUnitName", "Armar3HandUnit"}};

  Ice::CommunicatorHolder server(wire::makeCommunicator());
  wire::LocalLocator locator(server.communicator());
  wire::ComponentServer components(server.communicator(), **session,
                                   wire::servedComponentNames({group}));
  for (const auto& proxy : components.proxies())
    locator.addObject(proxy);
  EXPECT_NE(std::find(components.served().begin(), components.served().end(),
                      "Armar3HandUnit (HandUnit)"),
            components.served().end());

  Ice::CommunicatorHolder client(wire::makeCommunicator(locator.proxy()));
  wire::IceComponentDirectory directory(client.communicator(), wire::componentNames(group));
  std::vector<std::string> missing;
  ASSERT_TRUE(directory.waitReachable(10s, missing));
  auto hand = std::static_pointer_cast<components::HandUnit>(
      directory.find("RobotAPIInterfaces.handUnit", typeid(components::HandUnit)));
  ASSERT_TRUE(hand);
  auto served = std::static_pointer_cast<components::HandUnit>(
      (*session)->find("", typeid(components::HandUnit)));
  (*session)->start();
  hand->open("Gripper");
  EXPECT_TRUE(test::eventually([&] { return served->isOpen("Gripper"); }, 20s));
  (*session)->stop();
}

}  // namespace
}  // namespace scc
