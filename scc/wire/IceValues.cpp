#include "scc/wire/IceValues.h"

#include "scc/json/ValueCodec.h"

namespace scc::wire {

Params encodeParams(const runtime::RemoteStates::Parameters& params) {
  Params out;
  out.reserve(params.size());
  for (const auto& [name, value] : params)
    out.push_back(Param{name, value.type().docName(), json::encodePlainValue(value)});
  return out;
}

runtime::RemoteStates::Parameters decodeParams(const Params& params, std::string& error) {
  runtime::RemoteStates::Parameters out;
  out.reserve(params.size());
  for (const Param& p : params) {
    model::Type type = model::Type::parse(p.type);
    auto v = type.valid() ? json::parseAnyValue(p.json, type)
                          : Expected<model::Value>(Error{"unknown type '" + p.type + "'"});
    if (!v) {
      if (error.empty()) error = "parameter '" + p.name + "': " + v.error().message;
      continue;
    }
    out.emplace_back(p.name, std::move(*v));
  }
  return out;
}

std::size_t messageSizeLimit(const Ice::Communicator& communicator) {
  // Ice.MessageSizeMax is in KiB; 0 (or less) means no limit.
  const long long limitKb =
      communicator.getProperties()->getPropertyAsIntWithDefault("Ice.MessageSizeMax", 1024);
  return limitKb <= 0 ? 0 : static_cast<std::size_t>(limitKb) * 1024;
}

std::optional<std::string> overMessageLimit(const Params& params,
                                            const Ice::Communicator& communicator,
                                            const std::string& what) {
  const std::size_t limit = messageSizeLimit(communicator);
  if (limit == 0) return std::nullopt;
  constexpr std::size_t kRestOfTheMessage = 64 * 1024;  // header, ids, names, the other fields
  std::size_t size = kRestOfTheMessage;
  for (const Param& p : params)
    size += p.name.size() + p.type.size() + p.json.size() + 15;  // 3 sizes of up to 5 bytes
  if (size <= limit) return std::nullopt;
  auto mib = [](std::size_t bytes) { return std::to_string((bytes + (1 << 20) - 1) >> 20); };
  return what + " take about " + mib(size) + " MiB on the wire, over Ice.MessageSizeMax (" +
         std::to_string(limit / 1024) + " KiB = " + mib(limit) +
         " MiB); pass less, or raise Ice.MessageSizeMax for both sides (--ice-config)";
}

}  // namespace scc::wire
