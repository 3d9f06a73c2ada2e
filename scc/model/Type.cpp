#include "scc/model/Type.h"

#include <array>

namespace scc::model {
namespace {

struct KindName {
  TypeKind kind;
  std::string_view ice;
  std::string_view doc;
};

constexpr std::array kSingles = {
    KindName{TypeKind::Bool, "::armarx::BoolVariantData", "bool"},
    KindName{TypeKind::Int, "::armarx::IntVariantData", "int"},
    KindName{TypeKind::Float, "::armarx::FloatVariantData", "float"},
    KindName{TypeKind::Double, "::armarx::DoubleVariantData", "double"},
    KindName{TypeKind::String, "::armarx::StringVariantData", "string"},
    KindName{TypeKind::Vector3, "::armarx::Vector3Base", "Vector3"},
    KindName{TypeKind::Quaternion, "::armarx::QuaternionBase", "Quaternion"},
    KindName{TypeKind::Pose, "::armarx::PoseBase", "Pose"},
    KindName{TypeKind::FramedPosition, "::armarx::FramedPositionBase", "FramedPosition"},
    KindName{TypeKind::FramedDirection, "::armarx::FramedDirectionBase", "FramedDirection"},
    KindName{TypeKind::FramedOrientation, "::armarx::FramedOrientationBase", "FramedOrientation"},
    KindName{TypeKind::FramedPose, "::armarx::FramedPoseBase", "FramedPose"},
    KindName{TypeKind::Matrix, "::armarx::MatrixFloatBase", "Matrix"},
    KindName{TypeKind::ChannelRef, "::armarx::ChannelRefBase", "ChannelRef"},
    KindName{TypeKind::DatafieldRef, "::armarx::DatafieldRefBase", "DatafieldRef"},
};

constexpr std::string_view kListIce = "::armarx::SingleTypeVariantListBase";
constexpr std::string_view kMapIce = "::armarx::StringValueMapBase";

std::string_view strip(std::string_view s) {
  while (!s.empty() && s.front() == ' ')
    s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ')
    s.remove_suffix(1);
  return s;
}

}  // namespace

std::optional<TypeKind> singleKindOf(std::string_view name) {
  name = strip(name);
  for (const KindName& k : kSingles) {
    if (k.ice == name || k.doc == name) return k.kind;
  }
  // ArmarX also writes the ids without the leading "::".
  if (name.substr(0, 8) == "armarx::") {
    for (const KindName& k : kSingles) {
      if (k.ice.substr(2) == name) return k.kind;
    }
  }
  return std::nullopt;
}

std::string_view iceIdOf(TypeKind kind) {
  for (const KindName& k : kSingles) {
    if (k.kind == kind) return k.ice;
  }
  if (kind == TypeKind::List) return kListIce;
  if (kind == TypeKind::Map) return kMapIce;
  return {};
}

std::string_view docNameOf(TypeKind kind) {
  for (const KindName& k : kSingles) {
    if (k.kind == kind) return k.doc;
  }
  if (kind == TypeKind::List) return "List";
  if (kind == TypeKind::Map) return "Map";
  return {};
}

Type Type::parse(std::string_view text) {
  text = strip(text);
  std::size_t open = text.find('(');
  if (open == std::string_view::npos) {
    auto kind = singleKindOf(text);
    return kind ? single(*kind) : Type{};
  }
  if (text.back() != ')') return {};
  std::string_view head = strip(text.substr(0, open));
  std::string_view inner = text.substr(open + 1, text.size() - open - 2);
  TypeKind container = TypeKind::Invalid;
  if (head == kListIce || head == "List" || head == kListIce.substr(2)) container = TypeKind::List;
  if (head == kMapIce || head == "Map" || head == kMapIce.substr(2)) container = TypeKind::Map;
  if (container == TypeKind::Invalid) return {};
  auto element = singleKindOf(inner);
  if (!element) return {};
  return Type{container, *element};
}

std::string Type::iceId() const {
  if (!isContainer()) return std::string(iceIdOf(kind));
  return std::string(iceIdOf(kind)) + "(" + std::string(iceIdOf(element)) + ")";
}

std::string Type::docName() const {
  if (!isContainer()) return std::string(docNameOf(kind));
  return std::string(docNameOf(kind)) + "(" + std::string(docNameOf(element)) + ")";
}

}  // namespace scc::model
