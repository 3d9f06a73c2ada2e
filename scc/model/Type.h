#pragma once
// Parameter types: the ArmarX Ice type ids of scc-format(5), their short (docType) names and the
// containers List(T) and Map(T). Containers hold single values, as in ArmarX.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace scc::model {

enum class TypeKind : std::uint8_t {
  Invalid,
  Bool,
  Int,
  Float,
  Double,
  String,
  Vector3,
  Quaternion,
  Pose,
  FramedPosition,
  FramedDirection,
  FramedOrientation,
  FramedPose,
  Matrix,
  ChannelRef,
  DatafieldRef,
  List,
  Map,
};

struct Type {
  TypeKind kind = TypeKind::Invalid;
  TypeKind element = TypeKind::Invalid;  // for List and Map

  [[nodiscard]] bool valid() const { return kind != TypeKind::Invalid; }
  [[nodiscard]] bool isContainer() const { return kind == TypeKind::List || kind == TypeKind::Map; }
  friend bool operator==(const Type&, const Type&) = default;

  // Parses "::armarx::IntVariantData", "int", "::armarx::SingleTypeVariantListBase(...)",
  // "List(Vector3)", "Map(float)", ... Returns an invalid type if unknown.
  static Type parse(std::string_view text);
  static Type single(TypeKind kind) { return Type{kind, TypeKind::Invalid}; }

  // "::armarx::StringValueMapBase(::armarx::FloatVariantData)"
  [[nodiscard]] std::string iceId() const;
  // "Map(float)"
  [[nodiscard]] std::string docName() const;
};

// The Ice type id of a single (non-container) kind, "::armarx::FloatVariantData".
std::string_view iceIdOf(TypeKind kind);
// The short name of a single kind, "float".
std::string_view docNameOf(TypeKind kind);
// The kind of a single type given by Ice id or short name.
std::optional<TypeKind> singleKindOf(std::string_view name);

}  // namespace scc::model
