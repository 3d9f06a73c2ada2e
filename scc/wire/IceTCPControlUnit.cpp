// TCPControlUnit over Ice: poses cross as wire::Pose (exact), velocities as Vector3f.
#include "scc/wire/ComponentAdapters.h"
#include "scc/wire/ComponentWire.h"

namespace scc::wire {

namespace {

class TCPControlUnitServant : public TCPControlUnit {
 public:
  explicit TCPControlUnitServant(std::shared_ptr<components::TCPControlUnit> u)
      : u_(std::move(u)) {}
  Ice::StringSeq chains(const Ice::Current&) override { return u_->chains(); }
  void setTCPVelocity(std::string chain, Vector3f linear, Vector3f angular,
                      const Ice::Current&) override {
    served([&] { u_->setTCPVelocity(chain, toEigen(linear), toEigen(angular)); });
  }
  void moveTCPTo(std::string chain, Pose pose, bool orientation, const Ice::Current&) override {
    served([&] { u_->moveTCPTo(chain, toEigen(pose), orientation); });
  }
  void stop(std::string chain, const Ice::Current&) override {
    served([&] { u_->stop(chain); });
  }
  Pose tcpPose(std::string chain, const Ice::Current&) override {
    return served([&] { return toIce(u_->tcpPose(chain)); });
  }
  bool isMoving(std::string chain, const Ice::Current&) override {
    return served([&] { return u_->isMoving(chain); });
  }

 private:
  std::shared_ptr<components::TCPControlUnit> u_;
};

constexpr const char* kName = "TCPControlUnit";

class TCPControlUnitClient : public components::TCPControlUnit {
 public:
  explicit TCPControlUnitClient(std::shared_ptr<TCPControlUnitPrx> p) : p_(std::move(p)) {}
  std::vector<std::string> chains() const override {
    return remoteCall(kName, "chains", [&] { return p_->chains(); });
  }
  void setTCPVelocity(const std::string& chain, const Eigen::Vector3f& linear,
                      const Eigen::Vector3f& angular) override {
    remoteCall(kName, "setTCPVelocity",
               [&] { p_->setTCPVelocity(chain, toIce(linear), toIce(angular)); });
  }
  void moveTCPTo(const std::string& chain, const Eigen::Matrix4f& pose, bool orientation) override {
    remoteCall(kName, "moveTCPTo", [&] { p_->moveTCPTo(chain, toIce(pose), orientation); });
  }
  void stop(const std::string& chain) override {
    remoteCall(kName, "stop", [&] { p_->stop(chain); });
  }
  Eigen::Matrix4f tcpPose(const std::string& chain) const override {
    return remoteCall(kName, "tcpPose", [&] { return toEigen(p_->tcpPose(chain)); });
  }
  bool isMoving(const std::string& chain) const override {
    return remoteCall(kName, "isMoving", [&] { return p_->isMoving(chain); });
  }

 private:
  std::shared_ptr<TCPControlUnitPrx> p_;
};

}  // namespace

std::shared_ptr<Ice::Object> makeTCPControlUnitServant(
    std::shared_ptr<components::TCPControlUnit> unit) {
  return std::make_shared<TCPControlUnitServant>(std::move(unit));
}

std::shared_ptr<components::TCPControlUnit> makeTCPControlUnitClient(
    std::shared_ptr<TCPControlUnitPrx> proxy) {
  return std::make_shared<TCPControlUnitClient>(std::move(proxy));
}

}  // namespace scc::wire
