#include "scc/runtime/Conversions.h"

#include <cmath>
#include <sstream>

namespace scc::runtime {
namespace {

std::optional<double> asNumber(const model::Value& v) {
  if (const auto* i = v.get<std::int32_t>()) return *i;
  if (const auto* f = v.get<float>()) return *f;
  if (const auto* d = v.get<double>()) return *d;
  return std::nullopt;
}

}  // namespace

std::optional<model::Value> convertValue(model::ConversionKind kind, const model::Value& v) {
  switch (kind) {
    case model::ConversionKind::ToFloat:
      if (auto n = asNumber(v)) return static_cast<float>(*n);
      return std::nullopt;
    case model::ConversionKind::ToDouble:
      if (auto n = asNumber(v)) return *n;
      return std::nullopt;
    case model::ConversionKind::ToInt:
      if (auto n = asNumber(v)) return static_cast<std::int32_t>(std::lround(*n));
      return std::nullopt;
    case model::ConversionKind::ToString: {
      if (const auto* b = v.get<bool>()) return std::string(*b ? "true" : "false");
      if (const auto* i = v.get<std::int32_t>()) return std::to_string(*i);
      if (auto n = asNumber(v)) {
        std::ostringstream out;
        out << *n;
        return out.str();
      }
      return std::nullopt;
    }
    case model::ConversionKind::StripFrame:
      if (const auto* p = v.get<model::FramedPosition>()) return p->position;
      if (const auto* d = v.get<model::FramedDirection>()) return d->direction;
      if (const auto* o = v.get<model::FramedOrientation>()) return o->orientation;
      if (const auto* p = v.get<model::FramedPose>()) return p->pose;
      return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace scc::runtime
