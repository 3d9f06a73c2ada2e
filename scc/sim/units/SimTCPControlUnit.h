#pragma once
// TCPControlUnit over a simulated World: a Cartesian controller on the stepping thread that turns
// a TCP velocity (commanded, or from the pose error) into joint velocities of the chain with a
// damped least-squares inverse of the chain's Jacobian (RobotModel::jacobian), integrates them
// into joint references and sends those to the KinematicUnit as position targets. Reaching a
// pose, or stop(), leaves the joints holding (position mode).
//
// Why references, not joint velocities: the simulated joint motors follow a velocity only
// roughly under load (the shoulder carries the arm), so a resolved-rate loop on the measured
// joints lags and stops millimetres short; the joints' position controllers track a reference
// exactly, and the reference itself moves by the kinematics alone. A reference is kept within
// `maxLead` of the measured joints, so an arm blocked by the table does not wind up.
//
// Why DLS: dq = J^T (J J^T + lambda^2 I)^-1 v stays bounded near singularities (a stretched
// arm) and for targets out of reach, where the plain pseudo-inverse explodes; the arm then stops
// as close as it gets instead of shaking. The angular rows are scaled by `rotationScale` (mm per
// rad) so that one damping value suits both millimetres and radians.
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>

#include "scc/runtime/components/KinematicUnit.h"
#include "scc/runtime/components/TCPControlUnit.h"
#include "scc/sim/World.h"

namespace scc::sim {

struct TcpControlOptions {
  int period = 2;                     // steps between controller updates (2 ms at 1 kHz)
  float positionGain = 5.0f;          // 1/s: TCP velocity per mm of position error
  float orientationGain = 4.0f;       // 1/s: angular velocity per rad of orientation error
  float maxLinearVelocity = 200;      // mm/s, pose mode
  float maxAngularVelocity = 1.0;     // rad/s, pose mode
  float damping = 50.0f;              // lambda, mm (rows scaled, see above)
  float rotationScale = 200.0f;       // mm per rad
  float reachedPosition = 0.5f;       // mm: pose mode stops within this ...
  float reachedOrientation = 0.005f;  // ... and this (rad)
  float maxLead = 0.15f;              // rad (mm for prismatic joints): reference ahead of the joint
};

class SimTCPControlUnit : public components::TCPControlUnit {
 public:
  // Registers a step callback on `world`; the destructor removes it.
  SimTCPControlUnit(World& world, std::shared_ptr<components::KinematicUnit> joints,
                    TcpControlOptions options = {});
  ~SimTCPControlUnit() override;
  SimTCPControlUnit(const SimTCPControlUnit&) = delete;
  SimTCPControlUnit& operator=(const SimTCPControlUnit&) = delete;

  [[nodiscard]] std::vector<std::string> chains() const override;
  void setTCPVelocity(const std::string& chain, const Eigen::Vector3f& linear,
                      const Eigen::Vector3f& angular) override;
  void moveTCPTo(const std::string& chain, const Eigen::Matrix4f& pose, bool orientation) override;
  void stop(const std::string& chain) override;
  [[nodiscard]] Eigen::Matrix4f tcpPose(const std::string& chain) const override;
  [[nodiscard]] bool isMoving(const std::string& chain) const override;

 private:
  struct Command {
    enum class Kind { Velocity, Pose } kind = Kind::Velocity;
    Eigen::Matrix<float, 6, 1> velocity = Eigen::Matrix<float, 6, 1>::Zero();  // mm/s, rad/s
    Eigen::Matrix4f target = Eigen::Matrix4f::Identity();
    bool orientation = true;
    std::uint64_t sequence = 0;    // so that reaching a pose does not cancel a newer command
    std::vector<float> reference;  // chain joints, base to tip; empty until the first update
  };
  const Chain& chain(const std::string& name) const;  // std::invalid_argument when unknown
  void control(const Snapshot& s);
  // Joint velocities for a TCP twist (both global), limited to the joints' velocity limits.
  Eigen::VectorXf solve(const Chain& c, const std::vector<float>& q, const Eigen::Matrix4f& base,
                        Eigen::Matrix<float, 6, 1> twist, bool orientation) const;
  void hold(const Chain& c);
  void send(const Chain& c, const std::vector<float>& reference);
  [[nodiscard]] float jointAngleOf(const Snapshot& s, int joint) const;
  // One controller update of a command; false when it is done (pose reached).
  bool update(const Chain& c, Command& command, std::vector<float> q, const Eigen::Matrix4f& base,
              const Snapshot& s);

  World& world_;
  std::shared_ptr<const RobotModel> model_;
  std::shared_ptr<components::KinematicUnit> joints_;
  TcpControlOptions options_;
  mutable std::mutex mutex_;
  std::map<std::string, Command> active_;  // by chain
  std::uint64_t sequence_ = 0;
  std::vector<int> slots_;  // joint index -> index into the snapshot's joint arrays
  int callback_ = 0;
};

}  // namespace scc::sim
