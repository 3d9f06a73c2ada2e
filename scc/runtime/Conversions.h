#pragma once
// The named conversions of ParameterMapping@convert (scc/model/Conversion.h), applied at run time.
#include <optional>

#include "scc/model/Conversion.h"
#include "scc/model/Value.h"

namespace scc::runtime {

// The converted value, or nullopt when the conversion does not apply to this value.
std::optional<model::Value> convertValue(model::ConversionKind kind, const model::Value& v);

}  // namespace scc::runtime
