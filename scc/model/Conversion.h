#pragma once
// ext ParameterMapping@convert: the named conversions a mapping may apply between types.
#include <optional>
#include <span>
#include <string_view>

#include "scc/model/Type.h"

namespace scc::model {

enum class ConversionKind { ToFloat, ToDouble, ToInt, ToString, StripFrame };

struct ConversionInfo {
  ConversionKind kind;
  std::string_view name;
  std::string_view summary;
};

std::span<const ConversionInfo> knownConversions();
std::optional<ConversionKind> findConversion(std::string_view name);
// The type a conversion produces from `from`; invalid if it does not apply.
Type convertedType(ConversionKind kind, const Type& from);

}  // namespace scc::model
