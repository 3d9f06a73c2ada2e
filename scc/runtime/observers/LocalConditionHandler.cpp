#include "scc/runtime/observers/LocalConditionHandler.h"

#include "scc/support/Text.h"

namespace scc::runtime {

LocalConditionHandler::LocalConditionHandler() : dispatcher_([this] { dispatcherLoop(); }) {}

LocalConditionHandler::~LocalConditionHandler() {
  {
    std::lock_guard lock(queueMutex_);
    stopping_ = true;
  }
  queueChanged_.notify_all();
  dispatcher_.join();
  std::lock_guard lock(mutex_);
  for (auto& [id, c] : installed_) {
    for (auto& [observer, handle] : c.literals)
      observer->remove(handle);
  }
}

double LocalConditionHandler::now() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void LocalConditionHandler::addObserver(std::shared_ptr<ObserverBase> observer) {
  std::lock_guard lock(mutex_);
  observers_[observer->observerName()] = std::move(observer);
}

ObserverBase* LocalConditionHandler::observer(const std::string& name) const {
  std::lock_guard lock(mutex_);
  auto it = observers_.find(name);
  return it == observers_.end() ? nullptr : it->second.get();
}

std::optional<Value> LocalConditionHandler::read(std::string_view datafield) const {
  auto name = model::parseDatafieldName(datafield);
  if (!name) return std::nullopt;
  ObserverBase* o = observer(name->observer);
  if (o == nullptr) return std::nullopt;
  return o->getDatafield(name->channel, name->datafield);
}

std::uint64_t LocalConditionHandler::install(const ConditionSpec& spec, const ConditionOwner& owner,
                                             std::function<void()> fire, std::string& error) {
  std::uint64_t id = 0;
  {
    std::lock_guard lock(mutex_);
    id = nextId_++;
    Installed c;
    c.term = spec.term;
    c.truths.assign(spec.term.literals.size(), false);
    c.fire = std::move(fire);
    c.record = history_.size();
    history_.push_back({id, owner.statePath, spec.expression, now()});
    installed_.emplace(id, std::move(c));
  }
  std::vector<std::vector<Value>> args;  // for the view
  for (std::size_t k = 0; k < spec.term.literals.size(); ++k) {
    const model::Literal& lit = spec.term.literals[k];
    ObserverBase* o = observer(lit.field.observer);
    if (o == nullptr) {
      std::vector<std::string> names;
      {
        std::lock_guard lock(mutex_);
        for (const auto& [n, ob] : observers_)
          names.push_back(n);
      }
      error = "no observer '" + lit.field.observer + "' runs" +
              didYouMean(lit.field.observer, names) +
              (names.empty() ? "" : "; running: " + join(names, ", "));
      remove(id);
      return 0;
    }
    auto field = o->find(lit.field.channel, lit.field.datafield);
    if (!field) {
      error = "observer '" + lit.field.observer + "' has no datafield '" + lit.field.channel + "." +
              lit.field.datafield + "'";
      auto names = o->datafields(lit.field.channel);
      if (!names.empty()) error += didYouMean(lit.field.datafield, names);
      remove(id);
      return 0;
    }
    InstalledLiteral installed;
    installed.field = *field;
    installed.check = lit.check;
    for (const model::LiteralArgument& a : lit.args) {
      switch (a.kind) {
        case model::LiteralArgument::Kind::Number:
          installed.args.emplace_back(a.number);
          break;
        case model::LiteralArgument::Kind::String:
          installed.args.emplace_back(a.text);
          break;
        case model::LiteralArgument::Kind::Bool:
          installed.args.emplace_back(a.boolean);
          break;
        case model::LiteralArgument::Kind::Parameter: {
          std::optional<Value> v = owner.parameter ? owner.parameter(a.text) : std::nullopt;
          if (!v) {
            error =
                "condition argument '$" + a.text + "' is no input or local parameter of the state";
            remove(id);
            return 0;
          }
          installed.args.push_back(std::move(*v));
          break;
        }
      }
    }
    args.push_back(installed.args);
    installed.changed = [this, id, k](bool truth) { literalChanged(id, k, truth); };
    bool truth = false;
    std::uint64_t handle = o->install(std::move(installed), truth);
    std::lock_guard lock(mutex_);
    auto it = installed_.find(id);
    if (it == installed_.end()) {
      o->remove(handle);
      return 0;
    }
    it->second.literals.emplace_back(o, handle);
    it->second.truths[k] = truth;
  }
  // Built outside the lock: what a view shows from here on.
  auto shape = std::make_shared<const ConditionShape>(
      ConditionShape{owner.statePath, spec.expression, spec.term, std::move(args)});
  // A term that is already true when it is installed fires at once.
  std::lock_guard lock(mutex_);
  auto it = installed_.find(id);
  if (it == installed_.end()) return id;
  it->second.shape = std::move(shape);
  if (it->second.term.evaluate(it->second.truths)) {
    it->second.value = true;
    ++it->second.fired;
    history_[it->second.record].firedAt = now();
    dispatch(it->second.fire);
  }
  return id;
}

void LocalConditionHandler::literalChanged(std::uint64_t id, std::size_t literal, bool truth) {
  messages_.fetch_add(1, std::memory_order_relaxed);
  std::lock_guard lock(mutex_);
  auto it = installed_.find(id);
  if (it == installed_.end()) return;
  Installed& c = it->second;
  c.truths[literal] = truth;
  bool value = c.term.evaluate(c.truths);
  if (value && !c.value) {
    ++c.fired;
    history_[c.record].firedAt = now();
    dispatch(c.fire);  // fires on becoming true, once per change
  }
  c.value = value;
}

void LocalConditionHandler::remove(std::uint64_t handle) {
  std::vector<std::pair<ObserverBase*, std::uint64_t>> literals;
  {
    std::lock_guard lock(mutex_);
    auto it = installed_.find(handle);
    if (it == installed_.end()) return;
    literals = std::move(it->second.literals);
    history_[it->second.record].removedAt = now();
    if (it->second.shape) {  // a view shows it for a while (its last truths)
      removed_.push_back(viewOf(handle, it->second));
      if (removed_.size() > kKeptRemoved) removed_.pop_front();
    }
    installed_.erase(it);
  }
  for (auto& [observer, h] : literals)
    observer->remove(h);
}

std::vector<LocalConditionHandler::Record> LocalConditionHandler::history() const {
  std::lock_guard lock(mutex_);
  return history_;
}

LocalConditionHandler::ConditionView LocalConditionHandler::viewOf(std::uint64_t id,
                                                                   const Installed& c) const {
  const Record& r = history_[c.record];
  ConditionView v;
  v.id = id;
  v.shape = c.shape;
  v.truths = c.truths;
  v.value = c.value;
  v.fired = c.fired;
  v.installedAt = r.installedAt;
  v.firedAt = r.firedAt;
  v.removedAt = r.removedAt;
  return v;
}

LocalConditionHandler::ConditionsView LocalConditionHandler::view() const {
  ConditionsView out;
  std::lock_guard lock(mutex_);
  out.now = now();
  out.installed.reserve(installed_.size());
  for (const auto& [id, c] : installed_) {
    if (c.shape) out.installed.push_back(viewOf(id, c));
  }
  out.removed.assign(removed_.begin(), removed_.end());
  return out;
}

std::size_t LocalConditionHandler::active() const {
  std::lock_guard lock(mutex_);
  return installed_.size();
}

void LocalConditionHandler::dispatch(std::function<void()> f) {
  {
    std::lock_guard lock(queueMutex_);
    queue_.push_back(std::move(f));
  }
  queueChanged_.notify_one();
}

void LocalConditionHandler::dispatcherLoop() {
  std::unique_lock lock(queueMutex_);
  while (true) {
    queueChanged_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping
    auto f = std::move(queue_.front());
    queue_.pop_front();
    lock.unlock();
    f();
    lock.lock();
  }
}

}  // namespace scc::runtime
