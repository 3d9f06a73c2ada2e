#pragma once
// A simulated observer component whose datafields live in a runtime::ObserverBase: the
// Observer interface is answered from it, so each simulated observer only declares and updates
// its fields.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "scc/runtime/observers/ObserverBase.h"

namespace scc::sim {

template <typename Interface>
class ObserverBacked : public Interface {
 public:
  // The datafields, for the condition handler.
  [[nodiscard]] std::shared_ptr<runtime::ObserverBase> observer() const { return observer_; }

  [[nodiscard]] std::string observerName() const override { return observer_->observerName(); }
  [[nodiscard]] std::vector<std::string> channels() const override { return observer_->channels(); }
  [[nodiscard]] std::vector<std::string> datafields(const std::string& channel) const override {
    return observer_->datafields(channel);
  }
  [[nodiscard]] std::optional<model::Value> getDatafield(
      const std::string& channel, const std::string& datafield) const override {
    return observer_->getDatafield(channel, datafield);
  }

 protected:
  explicit ObserverBacked(std::string name)
      : observer_(std::make_shared<runtime::ObserverBase>(std::move(name))) {}

  std::shared_ptr<runtime::ObserverBase> observer_;
};

}  // namespace scc::sim
