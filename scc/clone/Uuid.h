#pragma once
// New state uuids for clones: random (version 4, upper-case 8-4-4-4-12 hex as the editor writes
// them), from std::random_device, or from a seed so that tests get the same uuids every run.
#include <cstdint>
#include <optional>
#include <random>
#include <string>

namespace scc::clone {

class UuidSource {
 public:
  // Seeded when `seed` is given, otherwise from std::random_device.
  explicit UuidSource(std::optional<std::uint64_t> seed = std::nullopt);

  std::string next();

 private:
  std::mt19937_64 engine_;
};

}  // namespace scc::clone
