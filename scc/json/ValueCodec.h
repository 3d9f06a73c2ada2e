#pragma once
// The ArmarX JSON encodings of parameter values (scc-format(5), "Types and values"), parsed and
// written with nlohmann-json:
//   single  {"type":"::armarx::SingleVariantBase","variant":{"typeName":"<id>","value":<v>}}
//   list    {"array":[<single>...],"type":"::armarx::SingleTypeVariantListBase"}
//   map     {"map":{"key":<single>...},"type":"::armarx::StringValueMapBase"}
// and a plain JSON form for the command line and results (5, "text", {"x":1,"y":2,"z":3},
// [..], {"key": ..}).
#include <string>
#include <string_view>

#include "scc/model/Type.h"
#include "scc/model/Value.h"
#include "scc/support/Expected.h"

namespace scc::json {

// Parses the ArmarX encoding and checks it against `type`.
Expected<model::Value> parseArmarXValue(std::string_view json, const model::Type& type);
// True if parseArmarXValue(json, type) certainly succeeds, decided without building the value
// (and without allocating) for the common shapes; false means "not known": ask
// parseArmarXValue, which gives the verdict and the message. Never true where the decoder
// would fail (ValueCheck.cpp lists what it leaves to the decoder).
bool knownValidArmarXValue(std::string_view json, const model::Type& type);
// Parses either encoding (the ArmarX one is recognised by its "type" key).
Expected<model::Value> parseAnyValue(std::string_view json, const model::Type& type);

// The ArmarX encoding of a value.
std::string encodeArmarXValue(const model::Value& value);
// The plain encoding of a value.
std::string encodePlainValue(const model::Value& value);

}  // namespace scc::json
