#include "scc/clone/Uuid.h"

#include <array>

namespace scc::clone {

namespace {

std::uint64_t randomSeed() {
  std::random_device device;
  // random_device gives 32 bits per call; two make the engine's 64-bit seed.
  return (static_cast<std::uint64_t>(device()) << 32) ^ device();
}

}  // namespace

UuidSource::UuidSource(std::optional<std::uint64_t> seed) : engine_(seed ? *seed : randomSeed()) {}

std::string UuidSource::next() {
  std::uint64_t hi = engine_();
  std::uint64_t lo = engine_();
  // RFC 4122 version 4 (random) and variant 10xx, so the uuid says how it was made.
  hi = (hi & ~std::uint64_t{0xF000}) | std::uint64_t{0x4000};
  lo = (lo & ~(std::uint64_t{0xC} << 60)) | (std::uint64_t{0x8} << 60);
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  out.reserve(36);
  auto put = [&](std::uint64_t word, int fromNibble, int count) {
    for (int i = 0; i < count; ++i)
      out += kHex[(word >> (4 * (fromNibble - i))) & 0xF];
  };
  put(hi, 15, 8);
  out += '-';
  put(hi, 7, 4);
  out += '-';
  put(hi, 3, 4);
  out += '-';
  put(lo, 15, 4);
  out += '-';
  put(lo, 11, 12);
  return out;
}

}  // namespace scc::clone
