// PlatformUnit over Ice.
#include "scc/wire/ComponentAdapters.h"
#include "scc/wire/ComponentWire.h"

namespace scc::wire {

namespace {

class PlatformUnitServant : public PlatformUnit {
 public:
  explicit PlatformUnitServant(std::shared_ptr<components::PlatformUnit> u) : u_(std::move(u)) {}
  void move(float vx, float vy, float omega, const Ice::Current&) override {
    served([&] { u_->move(vx, vy, omega); });
  }
  void moveTo(float x, float y, float yaw, float positional, float orientational,
              const Ice::Current&) override {
    served([&] { u_->moveTo(x, y, yaw, positional, orientational); });
  }
  void stop(const Ice::Current&) override {
    served([&] { u_->stop(); });
  }

 private:
  std::shared_ptr<components::PlatformUnit> u_;
};

constexpr const char* kName = "PlatformUnit";

class PlatformUnitClient : public components::PlatformUnit {
 public:
  explicit PlatformUnitClient(std::shared_ptr<PlatformUnitPrx> p) : p_(std::move(p)) {}
  void move(float vx, float vy, float omega) override {
    remoteCall(kName, "move", [&] { p_->move(vx, vy, omega); });
  }
  void moveTo(float x, float y, float yaw, float positional, float orientational) override {
    remoteCall(kName, "moveTo", [&] { p_->moveTo(x, y, yaw, positional, orientational); });
  }
  void stop() override {
    remoteCall(kName, "stop", [&] { p_->stop(); });
  }

 private:
  std::shared_ptr<PlatformUnitPrx> p_;
};

}  // namespace

std::shared_ptr<Ice::Object> makePlatformUnitServant(
    std::shared_ptr<components::PlatformUnit> unit) {
  return std::make_shared<PlatformUnitServant>(std::move(unit));
}

std::shared_ptr<components::PlatformUnit> makePlatformUnitClient(
    std::shared_ptr<PlatformUnitPrx> proxy) {
  return std::make_shared<PlatformUnitClient>(std::move(proxy));
}

}  // namespace scc::wire
