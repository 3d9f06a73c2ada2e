// The physics under ZeroForce's compliance (examples/RobotSkills TCPControlGroup): the iCub's
// wrist sensor reads a push on its hand, and a TCP velocity along the reading lets the hand yield,
// by the same amount whatever the solver's iterations. ZeroForce's loop is run here on the stepping
// thread, so no thread timing enters (tests/sim/zero-force.sh runs the skill itself).
#include <Eigen/Geometry>

#include "SimTestSupport.h"
#include "scc/sim/units/Scene.h"
#include "scc/sim/units/SimKinematicUnit.h"
#include "scc/sim/units/SimTCPControlUnit.h"

namespace scc::sim {
namespace {

// ZeroForce with threshold 3 N and gain 10 mm/s per N (zero-force.sh's), the push of
// tests/sim/scenes/icub-push-hand.scene.json (8 N towards -y on the hand for 0.6 s) 0.3 s after
// the tare. Returns the TCP's displacement (mm) once the loop has been calm for 1.5 s.
Eigen::Vector3f yieldToAPush(const WorldOptions& options) {
  auto scene = Scene::load(test::robotsDir() + "/icub-table.scene.json");
  auto model = RobotModel::load(scene.value().robot);
  World w(options);
  w.addRobot(model.value(), scene->basePose, scene->initialJoints);
  for (const SceneBox& t : scene->tables)
    w.addTable(t.name, t.size, t.pose);
  SimTCPControlUnit tcp(w, std::make_shared<SimKinematicUnit>(w));
  const auto force = [&] {
    return Eigen::Vector3f(tcp.tcpPose("RightArm").topLeftCorner<3, 3>() *
                           w.snapshot().forceTorqueReading("FT R").force);
  };
  w.step(200);
  Eigen::Vector3f tare = Eigen::Vector3f::Zero();
  for (int i = 0; i < 20; ++i, w.step(2))
    tare += force() / 20;
  const Eigen::Vector3f start = tcp.tcpPose("RightArm").topRightCorner<3, 1>();
  const double pushFrom = w.time() + 0.3, pushUntil = pushFrom + 0.6;
  Eigen::Vector3f external = Eigen::Vector3f::Zero();
  double calmSince = w.time();
  while (w.time() < pushUntil || w.time() - calmSince < 1.5) {
    const bool pushing = w.time() >= pushFrom && w.time() < pushUntil;
    w.setExternalForce("r_hand", pushing ? Eigen::Vector3f(0, -8, 0) : Eigen::Vector3f::Zero());
    external += 0.1f * (force() - tare - external);
    const bool calm = external.norm() < 3;
    if (!calm) calmSince = w.time();
    tcp.setTCPVelocity("RightArm", calm ? Eigen::Vector3f::Zero() : Eigen::Vector3f(10 * external),
                       Eigen::Vector3f::Zero());
    w.step(2);
    if (w.time() > 10) break;  // never calm: the check below fails
  }
  return tcp.tcpPose("RightArm").topRightCorner<3, 1>() - start;
}

TEST(Compliance, TheIcubsHandYieldsToAPushByTheSameAmountAtAnySolverSetting) {
  WorldOptions converged;  // ODE's defaults, and many iterations
  converged.solverIterations = 30;
  converged.overRelaxation = 1.3;
  for (const WorldOptions& options : {WorldOptions{}, converged}) {
    const Eigen::Vector3f moved = yieldToAPush(options);
    // 8 N read at the wrist for 0.6 s: 80 mm/s, less the filter's rise and the 3 N threshold.
    EXPECT_NEAR(-moved.y(), 44.0f, 3.0f) << options.solverIterations << " iterations";
    EXPECT_LT(Eigen::Vector2f(moved.x(), moved.z()).norm(), 5.0f) << "across the push";
  }
}

}  // namespace
}  // namespace scc::sim
