#include "scc/wire/IceComponents.h"

#include "scc/model/ProxyCatalog.h"
#include "scc/wire/ComponentKinds.h"

namespace scc::wire {

namespace {

std::string upperFirst(std::string s) {
  if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = static_cast<char>(s[0] - 'a' + 'A');
  return s;
}

}  // namespace

std::map<std::string, std::string> componentNames(const runtime::GroupRuntime& group) {
  std::map<std::string, std::string> out;
  for (const std::string& key : group.proxies) {
    std::string member = key.substr(key.find('.') + 1);
    std::string property =
        "ArmarX." + group.name + "RemoteStateOfferer." + upperFirst(member) + "Name";
    auto it = group.properties.find(property);
    out[key] = it != group.properties.end() ? it->second : member;
  }
  return out;
}

std::map<std::string, std::string> servedComponentNames(
    const std::vector<runtime::GroupRuntime>& groups) {
  std::map<std::string, std::string> out;
  for (const model::ProxyInfo& p : model::knownProxies()) {
    if (findComponentKind(p.component) != nullptr)
      out[std::string(p.member)] = "RobotAPIInterfaces." + std::string(p.member);
  }
  for (const runtime::GroupRuntime& group : groups) {
    for (const auto& [key, identity] : componentNames(group))
      out.emplace(identity, key);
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

std::shared_ptr<void> IceComponentDirectory::find(std::string_view proxyKey,
                                                  std::type_index type) const {
  std::lock_guard lock(mutex_);
  std::string key(proxyKey);
  if (auto it = clients_.find(key); it != clients_.end()) return it->second;
  auto name = names_.find(key);
  if (name == names_.end()) return nullptr;
  const ComponentKind* kind = findComponentKind(type);
  if (kind == nullptr) return nullptr;  // not one that travels over Ice
  std::shared_ptr<void> client = kind->client(communicator_->stringToProxy(name->second));
  clients_[key] = client;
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

bool IceComponentDirectory::waitReachable(std::chrono::milliseconds timeout,
                                          std::vector<std::string>& missing) const {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  while (true) {
    missing = unreachable();
    if (missing.empty()) return true;
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

void IceComponentDirectory::watch(
    std::chrono::milliseconds period,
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
