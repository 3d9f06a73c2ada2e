#include "scc/runtime/observers/ObserverBase.h"

#include <algorithm>
#include <cmath>

namespace scc::runtime {
namespace {

using model::CheckKind;
using model::Value;

std::optional<double> number(const Value& v) {
  if (const auto* b = v.get<bool>()) return *b ? 1.0 : 0.0;
  if (const auto* i = v.get<std::int32_t>()) return *i;
  if (const auto* f = v.get<float>()) return *f;
  if (const auto* d = v.get<double>()) return *d;
  return std::nullopt;
}

// The position part of a pose-like value, in mm.
std::optional<model::Vector3> position(const Value& v) {
  if (const auto* p = v.get<model::Vector3>()) return *p;
  if (const auto* p = v.get<model::Pose>()) return p->position;
  if (const auto* p = v.get<model::FramedPosition>()) return p->position;
  if (const auto* p = v.get<model::FramedPose>()) return p->pose.position;
  if (const auto* p = v.get<model::FramedDirection>()) return p->direction;
  return std::nullopt;
}

std::optional<double> magnitude(const Value& v) {
  if (auto p = position(v))
    return std::sqrt(double(p->x) * p->x + double(p->y) * p->y + double(p->z) * p->z);
  if (auto n = number(v)) return std::fabs(*n);
  return std::nullopt;
}

bool equalValues(const Value& a, const Value& b) {
  auto na = number(a);
  auto nb = number(b);
  if (na && nb) return *na == *nb;
  return a == b;
}

}  // namespace

bool evaluateCheck(CheckKind check, const Value& value, const std::vector<Value>& args) {
  if (!value.isSet()) return false;
  auto arg = [&](std::size_t i) { return i < args.size() ? number(args[i]) : std::nullopt; };
  switch (check) {
    case CheckKind::Valid:
      return true;
    case CheckKind::Equals:
      return !args.empty() && equalValues(value, args[0]);
    case CheckKind::Larger: {
      auto v = number(value);
      auto a = arg(0);
      return v && a && *v > *a;
    }
    case CheckKind::Smaller: {
      auto v = number(value);
      auto a = arg(0);
      return v && a && *v < *a;
    }
    case CheckKind::InRange: {
      auto v = number(value);
      auto lo = arg(0);
      auto hi = arg(1);
      return v && lo && hi && *v >= *lo && *v <= *hi;
    }
    case CheckKind::Approx: {
      auto v = number(value);
      auto target = arg(0);
      auto tolerance = arg(1);
      return v && target && tolerance && std::fabs(*v - *target) <= *tolerance;
    }
    case CheckKind::MagnitudeLarger: {
      auto m = magnitude(value);
      auto a = arg(0);
      return m && a && *m > *a;
    }
    case CheckKind::MagnitudeSmaller: {
      auto m = magnitude(value);
      auto a = arg(0);
      return m && a && *m < *a;
    }
    case CheckKind::PoseDistance: {
      auto p = position(value);
      auto q = args.empty() ? std::nullopt : position(args[0]);
      auto tolerance = arg(1);
      if (!p || !q || !tolerance) return false;
      double dx = p->x - q->x;
      double dy = p->y - q->y;
      double dz = p->z - q->z;
      return std::sqrt(dx * dx + dy * dy + dz * dz) <= *tolerance;
    }
    case CheckKind::Updated:
    case CheckKind::Changed:
      return false;  // need history: see ObserverBase::evaluate
  }
  return false;
}

std::uint32_t ObserverBase::declare(const std::string& channel, const std::string& datafield,
                                    model::Value initial) {
  std::lock_guard lock(mutex_);
  auto [it, inserted] = index_.emplace(std::make_pair(channel, datafield),
                                       static_cast<std::uint32_t>(fields_.size()));
  if (inserted) fields_.push_back({channel, datafield, std::move(initial), 0});
  return it->second;
}

void ObserverBase::set(std::uint32_t field, model::Value value) {
  std::lock_guard lock(mutex_);
  Field& f = fields_[field];
  f.value = std::move(value);
  ++f.updates;
}

bool ObserverBase::evaluate(InstalledLiteral& literal) const {
  const Field& f = fields_[literal.field];
  switch (literal.check) {
    case model::CheckKind::Updated: {
      bool updated = f.updates != literal.lastUpdate;
      literal.lastUpdate = f.updates;
      return updated;
    }
    case model::CheckKind::Changed: {
      bool changed = f.updates != literal.lastUpdate && !(f.value == literal.lastValue);
      literal.lastUpdate = f.updates;
      literal.lastValue = f.value;
      return changed;
    }
    default:
      return evaluateCheck(literal.check, f.value, literal.args);
  }
}

std::size_t ObserverBase::publish() {
  // Listeners are told outside the lock: they may install or remove literals.
  std::vector<std::pair<std::function<void(bool)>, bool>> changes;
  {
    std::lock_guard lock(mutex_);
    for (auto& [handle, literal] : literals_) {
      bool truth = evaluate(literal);
      if (truth == literal.truth) continue;
      literal.truth = truth;
      changes.emplace_back(literal.changed, truth);
    }
  }
  for (auto& [callback, truth] : changes)
    callback(truth);
  return changes.size();
}

std::optional<std::uint32_t> ObserverBase::find(const std::string& channel,
                                                const std::string& datafield) const {
  std::lock_guard lock(mutex_);
  auto it = index_.find({channel, datafield});
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

std::uint64_t ObserverBase::install(InstalledLiteral literal, bool& initialTruth) {
  std::lock_guard lock(mutex_);
  literal.lastUpdate = fields_[literal.field].updates;
  literal.lastValue = fields_[literal.field].value;
  literal.truth = evaluate(literal);
  initialTruth = literal.truth;
  std::uint64_t handle = nextHandle_++;
  literals_.emplace(handle, std::move(literal));
  return handle;
}

void ObserverBase::remove(std::uint64_t handle) {
  std::lock_guard lock(mutex_);
  literals_.erase(handle);
}

std::size_t ObserverBase::installedCount() const {
  std::lock_guard lock(mutex_);
  return literals_.size();
}

std::vector<std::string> ObserverBase::channels() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const Field& f : fields_) {
    if (out.empty() || out.back() != f.channel) {
      if (std::find(out.begin(), out.end(), f.channel) == out.end()) out.push_back(f.channel);
    }
  }
  return out;
}

std::vector<std::string> ObserverBase::datafields(const std::string& channel) const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> out;
  for (const Field& f : fields_) {
    if (f.channel == channel) out.push_back(f.datafield);
  }
  return out;
}

std::optional<model::Value> ObserverBase::getDatafield(const std::string& channel,
                                                       const std::string& datafield) const {
  std::lock_guard lock(mutex_);
  auto it = index_.find({channel, datafield});
  if (it == index_.end()) return std::nullopt;
  return fields_[it->second].value;
}

}  // namespace scc::runtime
