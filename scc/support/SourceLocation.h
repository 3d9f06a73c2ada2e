#pragma once
// A position in a source file: what every model node and every diagnostic carries.
#include <cstdint>
#include <limits>

namespace scc {

using FileId = std::uint32_t;
inline constexpr FileId kNoFile = std::numeric_limits<FileId>::max();

struct SourceLoc {
  FileId file = kNoFile;
  std::uint32_t line = 0;    // 1-based; 0 = unknown (the whole file)
  std::uint32_t column = 0;  // 1-based; 0 = unknown
  std::uint32_t offset = 0;  // byte offset of the element's '<', for attribute look-ups

  [[nodiscard]] bool valid() const { return file != kNoFile; }
  [[nodiscard]] bool hasLine() const { return line != 0; }
};

}  // namespace scc
