#pragma once
// Opening, closing and shaping the hands; a closed hand holds the object between its fingers.
#include <string>
#include <vector>

namespace scc::components {

class HandUnit {
 public:
  virtual ~HandUnit() = default;
  [[nodiscard]] virtual std::vector<std::string> hands() const = 0;
  [[nodiscard]] virtual std::vector<std::string> shapeNames(const std::string& hand) const = 0;
  virtual void open(const std::string& hand) = 0;
  virtual void close(const std::string& hand) = 0;
  // Throws std::invalid_argument for an unknown shape.
  virtual void setShape(const std::string& hand, const std::string& shape) = 0;
  // True once the last close or shape command has settled (every finger reached its target or
  // stalled against an object); false while the fingers move and after open.
  [[nodiscard]] virtual bool isClosed(const std::string& hand) const = 0;
  // True when every finger is at its open value (after open; a blocked finger keeps it false).
  [[nodiscard]] virtual bool isOpen(const std::string& hand) const = 0;
  // The object the hand holds, or "" (a grasp skill tells success from an empty hand by it).
  [[nodiscard]] virtual std::string heldObject(const std::string& hand) const = 0;
};

}  // namespace scc::components
