// KinematicUnit over Ice.
#include "scc/wire/ComponentAdapters.h"
#include "scc/wire/ComponentWire.h"

namespace scc::wire {

namespace {

components::ControlMode toCpp(ControlMode m) {
  switch (m) {
    case ControlMode::Position:
      return components::ControlMode::Position;
    case ControlMode::Velocity:
      return components::ControlMode::Velocity;
    case ControlMode::Torque:
      return components::ControlMode::Torque;
  }
  return components::ControlMode::Position;
}

ControlMode toIce(components::ControlMode m) {
  switch (m) {
    case components::ControlMode::Position:
      return ControlMode::Position;
    case components::ControlMode::Velocity:
      return ControlMode::Velocity;
    case components::ControlMode::Torque:
      return ControlMode::Torque;
  }
  return ControlMode::Position;
}

class KinematicUnitServant : public KinematicUnit {
 public:
  explicit KinematicUnitServant(std::shared_ptr<components::KinematicUnit> u) : u_(std::move(u)) {}
  Ice::StringSeq jointNames(const Ice::Current&) override { return u_->jointNames(); }
  void requestJoints(Ice::StringSeq joints, const Ice::Current&) override {
    served([&] { u_->requestJoints(joints); });
  }
  void releaseJoints(Ice::StringSeq joints, const Ice::Current&) override {
    served([&] { u_->releaseJoints(joints); });
  }
  void switchControlMode(ControlModeMap modes, const Ice::Current&) override {
    std::map<std::string, components::ControlMode> m;
    for (const auto& [joint, mode] : modes)
      m[joint] = toCpp(mode);
    served([&] { u_->switchControlMode(m); });
  }
  void setJointAngles(FloatMap v, const Ice::Current&) override {
    served([&] { u_->setJointAngles(v); });
  }
  void setJointVelocities(FloatMap v, const Ice::Current&) override {
    served([&] { u_->setJointVelocities(v); });
  }
  void setJointTorques(FloatMap v, const Ice::Current&) override {
    served([&] { u_->setJointTorques(v); });
  }

 private:
  std::shared_ptr<components::KinematicUnit> u_;
};

constexpr const char* kName = "KinematicUnit";

class KinematicUnitClient : public components::KinematicUnit {
 public:
  explicit KinematicUnitClient(std::shared_ptr<KinematicUnitPrx> p) : p_(std::move(p)) {}
  std::vector<std::string> jointNames() const override {
    return remoteCall(kName, "jointNames", [&] { return p_->jointNames(); });
  }
  void requestJoints(const std::vector<std::string>& j) override {
    remoteCall(kName, "requestJoints", [&] { p_->requestJoints(j); });
  }
  void releaseJoints(const std::vector<std::string>& j) override {
    remoteCall(kName, "releaseJoints", [&] { p_->releaseJoints(j); });
  }
  void switchControlMode(const std::map<std::string, components::ControlMode>& modes) override {
    ControlModeMap m;
    for (const auto& [joint, mode] : modes)
      m[joint] = toIce(mode);
    remoteCall(kName, "switchControlMode", [&] { p_->switchControlMode(m); });
  }
  void setJointAngles(const std::map<std::string, float>& v) override {
    remoteCall(kName, "setJointAngles", [&] { p_->setJointAngles(v); });
  }
  void setJointVelocities(const std::map<std::string, float>& v) override {
    remoteCall(kName, "setJointVelocities", [&] { p_->setJointVelocities(v); });
  }
  void setJointTorques(const std::map<std::string, float>& v) override {
    remoteCall(kName, "setJointTorques", [&] { p_->setJointTorques(v); });
  }

 private:
  std::shared_ptr<KinematicUnitPrx> p_;
};

}  // namespace

std::shared_ptr<Ice::Object> makeKinematicUnitServant(
    std::shared_ptr<components::KinematicUnit> unit) {
  return std::make_shared<KinematicUnitServant>(std::move(unit));
}

std::shared_ptr<components::KinematicUnit> makeKinematicUnitClient(
    std::shared_ptr<KinematicUnitPrx> proxy) {
  return std::make_shared<KinematicUnitClient>(std::move(proxy));
}

}  // namespace scc::wire
