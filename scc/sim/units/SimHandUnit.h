#pragma once
// HandUnit over a simulated World: the side file's hands and shapes; a closed hand holds the
// object between its fingers (the world's attachment rule, see World.h).
#include "scc/runtime/components/HandUnit.h"
#include "scc/sim/World.h"

namespace scc::sim {

class SimHandUnit : public components::HandUnit {
 public:
  explicit SimHandUnit(World& world) : world_(world) {}

  [[nodiscard]] std::vector<std::string> hands() const override;
  [[nodiscard]] std::vector<std::string> shapeNames(const std::string& hand) const override;
  void open(const std::string& hand) override { world_.openHand(hand); }
  void close(const std::string& hand) override { world_.closeHand(hand); }
  void setShape(const std::string& hand, const std::string& shape) override {
    world_.setHandShape(hand, shape);
  }
  [[nodiscard]] bool isClosed(const std::string& hand) const override;
  [[nodiscard]] bool isOpen(const std::string& hand) const override;
  [[nodiscard]] std::string heldObject(const std::string& hand) const override;

 private:
  World& world_;
};

}  // namespace scc::sim
