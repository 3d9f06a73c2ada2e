#include "scc/sim/units/SimTCPControlUnit.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <algorithm>
#include <stdexcept>

namespace scc::sim {

namespace {

std::string tcpFrame(const RobotModel& m, const Chain& c) {
  return !c.tcp.empty() ? c.tcp : m.links()[std::size_t(c.tipLink)].name;
}

// Joint values by joint index (RobotModel::framePose's fast path) from a snapshot.
std::vector<float> jointVector(const RobotModel& m, const Snapshot& s) {
  std::vector<float> q(m.joints().size(), 0.0f);
  const auto& movable = m.movableJoints();
  for (std::size_t k = 0; k < movable.size() && k < s.jointAngles.size(); ++k)
    q[std::size_t(movable[k])] = s.jointAngles[k];
  return q;
}

// rad (mm for prismatic joints): a joint this close to its reference has arrived.
constexpr float kSettled = 0.001f;

Eigen::Vector3f clampNorm(const Eigen::Vector3f& v, float max) {
  const float n = v.norm();
  return n > max ? Eigen::Vector3f(v * (max / n)) : v;
}

}  // namespace

SimTCPControlUnit::SimTCPControlUnit(World& world,
                                     std::shared_ptr<components::KinematicUnit> joints,
                                     TcpControlOptions options)
    : world_(world), model_(world.robot()), joints_(std::move(joints)), options_(options) {
  if (!model_) throw std::logic_error("TCPControlUnit: the world has no robot");
  if (options_.period < 1) throw std::invalid_argument("TCPControlUnit: period must be >= 1");
  slots_.assign(model_->joints().size(), 0);
  const auto& movable = model_->movableJoints();
  for (std::size_t k = 0; k < movable.size(); ++k)
    slots_[std::size_t(movable[k])] = int(k);
  callback_ = world_.onStep([this](const Snapshot& s) { control(s); });
}

SimTCPControlUnit::~SimTCPControlUnit() {
  world_.removeOnStep(callback_);
}

std::vector<std::string> SimTCPControlUnit::chains() const {
  std::vector<std::string> names;
  for (const auto& [name, c] : model_->chains())
    names.push_back(name);
  return names;
}

const Chain& SimTCPControlUnit::chain(const std::string& name) const {
  const auto it = model_->chains().find(name);
  if (it == model_->chains().end()) {
    std::string known;
    for (const auto& [n, c] : model_->chains())
      known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("TCPControlUnit: robot '" + model_->name() +
                                "' has no kinematic chain '" + name + "' (it has " + known + ")");
  }
  return it->second;
}

void SimTCPControlUnit::setTCPVelocity(const std::string& name, const Eigen::Vector3f& linear,
                                       const Eigen::Vector3f& angular) {
  chain(name);
  Command c;
  c.kind = Command::Kind::Velocity;
  c.velocity << linear, angular;
  std::lock_guard lock(mutex_);
  c.sequence = ++sequence_;
  // A new velocity for a chain already under velocity control keeps its joint reference:
  // re-anchoring it on the measured joints at every command (a servo loop sends one every few
  // ms) would let the arm sink under gravity by the position controllers' lag, command by command.
  if (const auto it = active_.find(name);
      it != active_.end() && it->second.kind == Command::Kind::Velocity)
    c.reference = std::move(it->second.reference);
  active_[name] = c;
}

void SimTCPControlUnit::moveTCPTo(const std::string& name, const Eigen::Matrix4f& pose,
                                  bool orientation) {
  chain(name);
  Command c;
  c.kind = Command::Kind::Pose;
  c.target = pose;
  c.orientation = orientation;
  std::lock_guard lock(mutex_);
  c.sequence = ++sequence_;
  active_[name] = c;
}

void SimTCPControlUnit::stop(const std::string& name) {
  const Chain& c = chain(name);
  {
    std::lock_guard lock(mutex_);
    active_.erase(name);
  }
  hold(c);
}

Eigen::Matrix4f SimTCPControlUnit::tcpPose(const std::string& name) const {
  const Chain& c = chain(name);
  std::vector<float> q;
  Eigen::Matrix4f base;
  world_.readSnapshot([&](const Snapshot& s) {
    q = jointVector(*model_, s);
    base = s.linkPoses[std::size_t(model_->rootLink())];
  });
  return model_->framePose(tcpFrame(*model_, c), std::span<const float>(q), base);
}

bool SimTCPControlUnit::isMoving(const std::string& name) const {
  chain(name);
  std::lock_guard lock(mutex_);
  return active_.count(name) != 0;
}

void SimTCPControlUnit::hold(const Chain& c) {
  std::map<std::string, components::ControlMode> modes;
  for (int j : c.joints)
    modes[model_->joints()[std::size_t(j)].name] = components::ControlMode::Position;
  joints_->switchControlMode(modes);
}

Eigen::VectorXf SimTCPControlUnit::solve(const Chain& c, const std::vector<float>& q,
                                         const Eigen::Matrix4f& base,
                                         Eigen::Matrix<float, 6, 1> twist, bool orientation) const {
  Eigen::Matrix<float, 6, Eigen::Dynamic> J =
      model_->jacobian(c.name, std::span<const float>(q), base);
  J.bottomRows<3>() *= options_.rotationScale;
  twist.tail<3>() *= options_.rotationScale;
  const Eigen::Index rows = orientation ? 6 : 3;
  const Eigen::MatrixXf Jr = J.topRows(rows);
  const Eigen::MatrixXf damped = Jr * Jr.transpose() + options_.damping * options_.damping *
                                                           Eigen::MatrixXf::Identity(rows, rows);
  Eigen::VectorXf dq = Jr.transpose() * damped.partialPivLu().solve(twist.head(rows));
  // One scale for all joints keeps the TCP's direction when a joint hits its velocity limit.
  float scale = 1.0f;
  const WorldOptions& w = world_.options();
  for (Eigen::Index i = 0; i < dq.size(); ++i) {
    const Joint& joint = model_->joints()[std::size_t(c.joints[std::size_t(i)])];
    const float limit = joint.maxVelocity > 0                ? joint.maxVelocity
                        : joint.type == JointType::Prismatic ? w.defaultMaxLinearVelocity
                                                             : w.defaultMaxVelocity;
    scale = std::max(scale, std::abs(dq[i]) / limit);
  }
  return dq / scale;
}

void SimTCPControlUnit::control(const Snapshot& s) {
  if (s.step % std::uint64_t(options_.period) != 0) return;
  std::map<std::string, Command> active;
  {
    std::lock_guard lock(mutex_);
    if (active_.empty()) return;
    active = active_;
  }
  const std::vector<float> q = jointVector(*model_, s);
  const Eigen::Matrix4f base = s.linkPoses[std::size_t(model_->rootLink())];
  for (auto& [name, command] : active) {
    const Chain& c = model_->chains().at(name);
    const bool running = update(c, command, q, base, s);
    std::lock_guard lock(mutex_);
    const auto it = active_.find(name);
    if (it == active_.end() || it->second.sequence != command.sequence)
      continue;  // stopped or replaced meanwhile
    if (running)
      it->second.reference = command.reference;
    else
      active_.erase(it);
  }
}

bool SimTCPControlUnit::update(const Chain& c, Command& command, std::vector<float> q,
                               const Eigen::Matrix4f& base, const Snapshot& s) {
  const auto& joints = model_->joints();
  if (command.reference.empty())
    for (int j : c.joints)
      command.reference.push_back(q[std::size_t(j)]);
  // The kinematics at the reference (the other joints, e.g. a torso, as measured).
  for (std::size_t i = 0; i < c.joints.size(); ++i)
    q[std::size_t(c.joints[i])] = command.reference[i];
  Eigen::Matrix<float, 6, 1> twist = command.velocity;
  bool orientation = true;
  if (command.kind == Command::Kind::Pose) {
    orientation = command.orientation;
    const Eigen::Matrix4f now =
        model_->framePose(tcpFrame(*model_, c), std::span<const float>(q), base);
    const Eigen::Vector3f dp = command.target.topRightCorner<3, 1>() - now.topRightCorner<3, 1>();
    const Eigen::AngleAxisf rotation(Eigen::Matrix3f(command.target.topLeftCorner<3, 3>() *
                                                     now.topLeftCorner<3, 3>().transpose()));
    const Eigen::Vector3f dr =
        orientation ? Eigen::Vector3f(rotation.angle() * rotation.axis()) : Eigen::Vector3f::Zero();
    if (dp.norm() < options_.reachedPosition && dr.norm() < options_.reachedOrientation) {
      send(c, command.reference);  // the joints settle on the reference and hold there
      // Done once the joints are there too (their position controllers lag a little).
      for (std::size_t i = 0; i < c.joints.size(); ++i)
        if (std::abs(jointAngleOf(s, c.joints[i]) - command.reference[i]) > kSettled) return true;
      return false;
    }
    // Two block assignments, not a comma initializer: GCC 12 at -O3 reports the latter falsely
    // as -Warray-bounds inside Eigen.
    twist.head<3>() = clampNorm(options_.positionGain * dp, options_.maxLinearVelocity);
    twist.tail<3>() = clampNorm(options_.orientationGain * dr, options_.maxAngularVelocity);
  }
  const Eigen::VectorXf dq = solve(c, q, base, twist, orientation);
  const float dt = float(options_.period * world_.stepSize());
  for (std::size_t i = 0; i < c.joints.size(); ++i) {
    const Joint& joint = joints[std::size_t(c.joints[i])];
    const float measured = s.jointAngles.empty() ? 0.0f : jointAngleOf(s, c.joints[i]);
    float r = command.reference[i] + dq[Eigen::Index(i)] * dt;
    if (joint.limited()) r = std::clamp(r, joint.lower, joint.upper);
    const float lead =
        joint.type == JointType::Prismatic ? options_.maxLead * 100 : options_.maxLead;
    command.reference[i] = std::clamp(r, measured - lead, measured + lead);
  }
  send(c, command.reference);
  return true;
}

void SimTCPControlUnit::send(const Chain& c, const std::vector<float>& reference) {
  std::map<std::string, float> angles;
  for (std::size_t i = 0; i < c.joints.size(); ++i)
    angles[model_->joints()[std::size_t(c.joints[i])].name] = reference[i];
  joints_->setJointAngles(angles);
}

float SimTCPControlUnit::jointAngleOf(const Snapshot& s, int joint) const {
  return s.jointAngles[std::size_t(slots_[std::size_t(joint)])];
}

}  // namespace scc::sim
