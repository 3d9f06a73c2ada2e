#pragma once
// An observer with its datafields (paper 3.3.3.1): a sensor source declares its datafields
// once, updates them after each sensor cycle and publishes; publishing evaluates the literals
// installed on the observer and tells their listeners only when a literal's truth changes.
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "scc/model/ConditionExpression.h"
#include "scc/runtime/components/Observer.h"

namespace scc::runtime {

// A literal as installed: a check on one datafield with its arguments resolved.
struct InstalledLiteral {
  std::uint32_t field = 0;
  model::CheckKind check = model::CheckKind::Equals;
  std::vector<model::Value> args;     // numbers as double, strings, bools, $parameters' values
  std::function<void(bool)> changed;  // called with the new truth when it changes
  bool truth = false;
  std::uint64_t lastUpdate = 0;  // for updated/changed: the update count seen last
  model::Value lastValue;        // for changed
};

class ObserverBase : public components::Observer {
 public:
  explicit ObserverBase(std::string name) : name_(std::move(name)) {}

  // --- for the sensor side (one thread)
  std::uint32_t declare(const std::string& channel, const std::string& datafield,
                        model::Value initial);
  void set(std::uint32_t field, model::Value value);  // a new sensor value (counts as an update)
  // After a sensor cycle: evaluates every installed literal; returns how many changed truth.
  std::size_t publish();

  // --- for conditions (any thread)
  [[nodiscard]] std::optional<std::uint32_t> find(const std::string& channel,
                                                  const std::string& datafield) const;
  // Installs a literal; its truth is evaluated at once and `changed` is called on every change
  // after that. Returns a handle for remove.
  std::uint64_t install(InstalledLiteral literal, bool& initialTruth);
  void remove(std::uint64_t handle);
  [[nodiscard]] std::size_t installedCount() const;

  // --- components::Observer
  [[nodiscard]] std::string observerName() const override { return name_; }
  [[nodiscard]] std::vector<std::string> channels() const override;
  [[nodiscard]] std::vector<std::string> datafields(const std::string& channel) const override;
  [[nodiscard]] std::optional<model::Value> getDatafield(
      const std::string& channel, const std::string& datafield) const override;

 private:
  struct Field {
    std::string channel;
    std::string datafield;
    model::Value value;
    std::uint64_t updates = 0;
  };
  [[nodiscard]] bool evaluate(InstalledLiteral& literal) const;

  std::string name_;
  mutable std::mutex mutex_;
  std::vector<Field> fields_;
  std::map<std::pair<std::string, std::string>, std::uint32_t> index_;
  std::map<std::uint64_t, InstalledLiteral> literals_;
  std::uint64_t nextHandle_ = 1;
};

// Evaluates one check on a datafield value (exposed for tests and the benchmark).
bool evaluateCheck(model::CheckKind check, const model::Value& value,
                   const std::vector<model::Value>& args);

}  // namespace scc::runtime
