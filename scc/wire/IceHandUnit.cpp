// HandUnit over Ice.
#include "scc/wire/ComponentAdapters.h"
#include "scc/wire/ComponentWire.h"

namespace scc::wire {

namespace {

class HandUnitServant : public HandUnit {
 public:
  explicit HandUnitServant(std::shared_ptr<components::HandUnit> u) : u_(std::move(u)) {}
  Ice::StringSeq hands(const Ice::Current&) override { return u_->hands(); }
  Ice::StringSeq shapeNames(std::string hand, const Ice::Current&) override {
    return served([&] { return u_->shapeNames(hand); });
  }
  void open(std::string hand, const Ice::Current&) override {
    served([&] { u_->open(hand); });
  }
  void close(std::string hand, const Ice::Current&) override {
    served([&] { u_->close(hand); });
  }
  void setShape(std::string hand, std::string shape, const Ice::Current&) override {
    served([&] { u_->setShape(hand, shape); });
  }
  bool isClosed(std::string hand, const Ice::Current&) override {
    return served([&] { return u_->isClosed(hand); });
  }
  bool isOpen(std::string hand, const Ice::Current&) override {
    return served([&] { return u_->isOpen(hand); });
  }
  std::string heldObject(std::string hand, const Ice::Current&) override {
    return served([&] { return u_->heldObject(hand); });
  }

 private:
  std::shared_ptr<components::HandUnit> u_;
};

constexpr const char* kName = "HandUnit";

class HandUnitClient : public components::HandUnit {
 public:
  explicit HandUnitClient(std::shared_ptr<HandUnitPrx> p) : p_(std::move(p)) {}
  std::vector<std::string> hands() const override {
    return remoteCall(kName, "hands", [&] { return p_->hands(); });
  }
  std::vector<std::string> shapeNames(const std::string& hand) const override {
    return remoteCall(kName, "shapeNames", [&] { return p_->shapeNames(hand); });
  }
  void open(const std::string& hand) override {
    remoteCall(kName, "open", [&] { p_->open(hand); });
  }
  void close(const std::string& hand) override {
    remoteCall(kName, "close", [&] { p_->close(hand); });
  }
  void setShape(const std::string& hand, const std::string& shape) override {
    remoteCall(kName, "setShape", [&] { p_->setShape(hand, shape); });
  }
  bool isClosed(const std::string& hand) const override {
    return remoteCall(kName, "isClosed", [&] { return p_->isClosed(hand); });
  }
  bool isOpen(const std::string& hand) const override {
    return remoteCall(kName, "isOpen", [&] { return p_->isOpen(hand); });
  }
  std::string heldObject(const std::string& hand) const override {
    return remoteCall(kName, "heldObject", [&] { return p_->heldObject(hand); });
  }

 private:
  std::shared_ptr<HandUnitPrx> p_;
};

}  // namespace

std::shared_ptr<Ice::Object> makeHandUnitServant(std::shared_ptr<components::HandUnit> unit) {
  return std::make_shared<HandUnitServant>(std::move(unit));
}

std::shared_ptr<components::HandUnit> makeHandUnitClient(std::shared_ptr<HandUnitPrx> proxy) {
  return std::make_shared<HandUnitClient>(std::move(proxy));
}

}  // namespace scc::wire
