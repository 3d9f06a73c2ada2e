#include "scc/runtime/ice/IceValues.h"

#include "scc/io/ValueCodec.h"

namespace scc::wire {

Params encodeParams(const runtime::RemoteStates::Parameters& params) {
  Params out;
  out.reserve(params.size());
  for (const auto& [name, value] : params)
    out.push_back(Param{name, value.type().docName(), io::encodePlainValue(value)});
  return out;
}

runtime::RemoteStates::Parameters decodeParams(const Params& params, std::string& error) {
  runtime::RemoteStates::Parameters out;
  out.reserve(params.size());
  for (const Param& p : params) {
    model::Type type = model::Type::parse(p.type);
    auto v = type.valid() ? io::parseAnyValue(p.json, type)
                          : Expected<model::Value>(Error{"unknown type '" + p.type + "'"});
    if (!v) {
      if (error.empty()) error = "parameter '" + p.name + "': " + v.error().message;
      continue;
    }
    out.emplace_back(p.name, std::move(*v));
  }
  return out;
}

}  // namespace scc::wire
