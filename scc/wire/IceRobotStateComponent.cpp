// RobotStateComponent over Ice: frames' global poses cross as wire::Pose (exact).
#include "scc/wire/ComponentAdapters.h"
#include "scc/wire/ComponentWire.h"

namespace scc::wire {

namespace {

class RobotStateComponentServant : public RobotStateComponent {
 public:
  explicit RobotStateComponentServant(std::shared_ptr<components::RobotStateComponent> c)
      : c_(std::move(c)) {}
  std::string robotName(const Ice::Current&) override { return c_->robotName(); }
  Ice::StringSeq frames(const Ice::Current&) override { return c_->frames(); }
  std::string rootFrame(const Ice::Current&) override { return c_->rootFrame(); }
  Pose globalPose(std::string frame, const Ice::Current&) override {
    return served([&] { return toIce(c_->globalPose(frame)); });
  }
  FloatMap jointAngles(const Ice::Current&) override { return c_->jointAngles(); }

 private:
  std::shared_ptr<components::RobotStateComponent> c_;
};

constexpr const char* kName = "RobotStateComponent";

class RobotStateComponentClient : public components::RobotStateComponent {
 public:
  explicit RobotStateComponentClient(std::shared_ptr<RobotStateComponentPrx> p)
      : p_(std::move(p)) {}
  std::string robotName() const override {
    return remoteCall(kName, "robotName", [&] { return p_->robotName(); });
  }
  std::vector<std::string> frames() const override {
    return remoteCall(kName, "frames", [&] { return p_->frames(); });
  }
  std::string rootFrame() const override {
    return remoteCall(kName, "rootFrame", [&] { return p_->rootFrame(); });
  }
  Eigen::Matrix4f globalPose(const std::string& frame) const override {
    return remoteCall(kName, "globalPose", [&] { return toEigen(p_->globalPose(frame)); });
  }
  std::map<std::string, float> jointAngles() const override {
    return remoteCall(kName, "jointAngles", [&] { return p_->jointAngles(); });
  }

 private:
  std::shared_ptr<RobotStateComponentPrx> p_;
};

}  // namespace

std::shared_ptr<Ice::Object> makeRobotStateComponentServant(
    std::shared_ptr<components::RobotStateComponent> c) {
  return std::make_shared<RobotStateComponentServant>(std::move(c));
}

std::shared_ptr<components::RobotStateComponent> makeRobotStateComponentClient(
    std::shared_ptr<RobotStateComponentPrx> proxy) {
  return std::make_shared<RobotStateComponentClient>(std::move(proxy));
}

}  // namespace scc::wire
