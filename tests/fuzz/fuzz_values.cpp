// libFuzzer target over the value codec and the condition parser on their own, without XML
// around them (faster, and reaches texts an attribute would not hold). The first byte picks
// what the rest is:
//   0..44  JSON for a value of one of the 15 single types, List(T) of them or Map(T) of them
//   45     a condition expression
//   46     a type name (Type::parse), and its names read back
// Other values wrap around.
#include <cstdint>
#include <string>
#include <string_view>

#include "FuzzChecks.h"
#include "scc/model/Type.h"

namespace {

constexpr int kSingles = 15;  // Bool .. DatafieldRef

scc::model::Type typeFor(int index) {
  using scc::model::TypeKind;
  auto single = static_cast<TypeKind>(static_cast<int>(TypeKind::Bool) + index % kSingles);
  switch (index / kSingles) {
    case 0:
      return scc::model::Type::single(single);
    case 1:
      return scc::model::Type{TypeKind::List, single};
    default:
      return scc::model::Type{TypeKind::Map, single};
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  if (size == 0) return 0;
  int selector = bytes[0] % (3 * kSingles + 2);
  std::string_view text(reinterpret_cast<const char*>(bytes) + 1, size - 1);
  if (selector < 3 * kSingles) {
    scc::fuzz::checkValue(text, typeFor(selector));
  } else if (selector == 3 * kSingles) {
    scc::fuzz::checkCondition(text);
  } else {
    // A type that parses is named the same by both of its names.
    scc::model::Type type = scc::model::Type::parse(text);
    if (type.valid()) {
      if (scc::model::Type::parse(type.iceId()) != type)
        scc::fuzz::violated("a type's Ice id does not parse back", text);
      if (scc::model::Type::parse(type.docName()) != type)
        scc::fuzz::violated("a type's short name does not parse back", text);
    }
  }
  return 0;
}
