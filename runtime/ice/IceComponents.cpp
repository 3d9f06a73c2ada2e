#include "runtime/ice/IceComponents.h"

#include <stdexcept>

namespace scc::wire {

namespace {

components::ControlMode toCpp(ControlMode m) {
  switch (m) {
    case ControlMode::Position: return components::ControlMode::Position;
    case ControlMode::Velocity: return components::ControlMode::Velocity;
    case ControlMode::Torque: return components::ControlMode::Torque;
  }
  return components::ControlMode::Position;
}

ControlMode toIce(components::ControlMode m) {
  switch (m) {
    case components::ControlMode::Position: return ControlMode::Position;
    case components::ControlMode::Velocity: return ControlMode::Velocity;
    case components::ControlMode::Torque: return ControlMode::Torque;
  }
  return ControlMode::Position;
}

class KinematicUnitServant : public KinematicUnit {
public:
  explicit KinematicUnitServant(std::shared_ptr<components::KinematicUnit> u) : u_(std::move(u)) {}
  Ice::StringSeq jointNames(const Ice::Current&) override { return u_->jointNames(); }
  void requestJoints(Ice::StringSeq joints, const Ice::Current&) override { u_->requestJoints(joints); }
  void releaseJoints(Ice::StringSeq joints, const Ice::Current&) override { u_->releaseJoints(joints); }
  void switchControlMode(ControlModeMap modes, const Ice::Current&) override {
    std::map<std::string, components::ControlMode> m;
    for (const auto& [joint, mode] : modes) m[joint] = toCpp(mode);
    u_->switchControlMode(m);
  }
  void setJointAngles(FloatMap v, const Ice::Current&) override { u_->setJointAngles(v); }
  void setJointVelocities(FloatMap v, const Ice::Current&) override { u_->setJointVelocities(v); }
  void setJointTorques(FloatMap v, const Ice::Current&) override { u_->setJointTorques(v); }

private:
  std::shared_ptr<components::KinematicUnit> u_;
};

template <typename F>
auto remoteCall(const char* what, F&& f) {
  try {
    return f();
  } catch (const Ice::Exception& e) {
    throw std::runtime_error(std::string("KinematicUnit.") + what + " over Ice failed: " + e.ice_id());
  }
}

class KinematicUnitClient : public components::KinematicUnit {
public:
  explicit KinematicUnitClient(std::shared_ptr<KinematicUnitPrx> p) : p_(std::move(p)) {}
  std::vector<std::string> jointNames() const override {
    return remoteCall("jointNames", [&] { return p_->jointNames(); });
  }
  void requestJoints(const std::vector<std::string>& j) override {
    remoteCall("requestJoints", [&] { p_->requestJoints(j); });
  }
  void releaseJoints(const std::vector<std::string>& j) override {
    remoteCall("releaseJoints", [&] { p_->releaseJoints(j); });
  }
  void switchControlMode(const std::map<std::string, components::ControlMode>& modes) override {
    ControlModeMap m;
    for (const auto& [joint, mode] : modes) m[joint] = toIce(mode);
    remoteCall("switchControlMode", [&] { p_->switchControlMode(m); });
  }
  void setJointAngles(const std::map<std::string, float>& v) override {
    remoteCall("setJointAngles", [&] { p_->setJointAngles(v); });
  }
  void setJointVelocities(const std::map<std::string, float>& v) override {
    remoteCall("setJointVelocities", [&] { p_->setJointVelocities(v); });
  }
  void setJointTorques(const std::map<std::string, float>& v) override {
    remoteCall("setJointTorques", [&] { p_->setJointTorques(v); });
  }

private:
  std::shared_ptr<KinematicUnitPrx> p_;
};

std::string upperFirst(std::string s) {
  if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = static_cast<char>(s[0] - 'a' + 'A');
  return s;
}

}  // namespace

std::shared_ptr<Ice::Object> makeKinematicUnitServant(std::shared_ptr<components::KinematicUnit> unit) {
  return std::make_shared<KinematicUnitServant>(std::move(unit));
}

std::shared_ptr<components::KinematicUnit> makeKinematicUnitClient(std::shared_ptr<KinematicUnitPrx> proxy) {
  return std::make_shared<KinematicUnitClient>(std::move(proxy));
}

std::map<std::string, std::string> componentNames(const runtime::GroupRuntime& group) {
  std::map<std::string, std::string> out;
  for (const std::string& key : group.proxies) {
    std::string member = key.substr(key.find('.') + 1);
    std::string property = "ArmarX." + group.name + "RemoteStateOfferer." + upperFirst(member) + "Name";
    auto it = group.properties.find(property);
    out[key] = it != group.properties.end() ? it->second : member;
  }
  return out;
}

IceComponentDirectory::IceComponentDirectory(std::shared_ptr<Ice::Communicator> communicator,
                                             std::map<std::string, std::string> names)
    : communicator_(std::move(communicator)), names_(std::move(names)) {}

IceComponentDirectory::~IceComponentDirectory() {
  {
    std::lock_guard lock(watchMutex_);
    stopping_ = true;
  }
  stop_.notify_all();
  if (watcher_.joinable()) watcher_.join();
}

std::shared_ptr<void> IceComponentDirectory::find(std::string_view proxyKey, std::type_index type) const {
  std::lock_guard lock(mutex_);
  std::string key(proxyKey);
  if (auto it = clients_.find(key); it != clients_.end()) return it->second;
  auto name = names_.find(key);
  if (name == names_.end()) return nullptr;
  std::shared_ptr<void> client;
  if (type == std::type_index(typeid(components::KinematicUnit))) {
    auto prx = Ice::uncheckedCast<KinematicUnitPrx>(communicator_->stringToProxy(name->second));
    client = makeKinematicUnitClient(prx);
  }
  if (client) clients_[key] = client;
  return client;
}

std::vector<std::string> IceComponentDirectory::unreachable() const {
  std::vector<std::string> missing;
  for (const auto& [key, name] : names_) {
    try {
      communicator_->stringToProxy(name)->ice_timeout(500)->ice_ping();
    } catch (const Ice::Exception&) {
      missing.push_back(key + " (" + name + ")");
    }
  }
  return missing;
}

bool IceComponentDirectory::waitReachable(std::chrono::milliseconds timeout, std::vector<std::string>& missing) const {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    missing = unreachable();
    if (missing.empty()) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void IceComponentDirectory::watch(std::chrono::milliseconds period,
                                  std::function<void(bool, const std::vector<std::string>&)> changed) {
  watcher_ = std::thread([this, period, changed = std::move(changed)] {
    bool up = true;
    std::unique_lock lock(watchMutex_);
    while (!stop_.wait_for(lock, period, [this] { return stopping_; })) {
      lock.unlock();
      std::vector<std::string> missing = unreachable();
      lock.lock();
      if (missing.empty() != up) {
        up = missing.empty();
        changed(up, missing);
      }
    }
  });
}

}  // namespace scc::wire
