#include "scc/model/Conversion.h"

#include <array>

namespace scc::model {
namespace {

constexpr std::array kConversions = {
    ConversionInfo{ConversionKind::ToFloat, "toFloat", "int or double to float"},
    ConversionInfo{ConversionKind::ToDouble, "toDouble", "int or float to double"},
    ConversionInfo{ConversionKind::ToInt, "toInt", "float or double to int (rounded to nearest)"},
    ConversionInfo{ConversionKind::ToString, "toString", "bool, int, float or double to its text"},
    ConversionInfo{ConversionKind::StripFrame, "stripFrame",
                   "FramedPosition/FramedDirection to Vector3, FramedOrientation to Quaternion, "
                   "FramedPose to Pose"},
};

bool isNumber(TypeKind k) {
  return k == TypeKind::Int || k == TypeKind::Float || k == TypeKind::Double;
}

}  // namespace

std::span<const ConversionInfo> knownConversions() {
  return kConversions;
}

std::optional<ConversionKind> findConversion(std::string_view name) {
  for (const ConversionInfo& c : kConversions) {
    if (c.name == name) return c.kind;
  }
  return std::nullopt;
}

Type convertedType(ConversionKind kind, const Type& from) {
  if (from.isContainer()) return {};
  switch (kind) {
    case ConversionKind::ToFloat:
      return isNumber(from.kind) ? Type::single(TypeKind::Float) : Type{};
    case ConversionKind::ToDouble:
      return isNumber(from.kind) ? Type::single(TypeKind::Double) : Type{};
    case ConversionKind::ToInt:
      return isNumber(from.kind) ? Type::single(TypeKind::Int) : Type{};
    case ConversionKind::ToString:
      return isNumber(from.kind) || from.kind == TypeKind::Bool ? Type::single(TypeKind::String)
                                                                : Type{};
    case ConversionKind::StripFrame:
      switch (from.kind) {
        case TypeKind::FramedPosition:
        case TypeKind::FramedDirection:
          return Type::single(TypeKind::Vector3);
        case TypeKind::FramedOrientation:
          return Type::single(TypeKind::Quaternion);
        case TypeKind::FramedPose:
          return Type::single(TypeKind::Pose);
        default:
          return {};
      }
  }
  return {};
}

}  // namespace scc::model
