// Parameter types (scc-format(5), "Types and values"): Ice ids, short docType names, containers in
// both spellings, and names that are not types.
#include <gtest/gtest.h>

#include "scc/model/Type.h"

namespace scc::model {
namespace {

struct Single {
  TypeKind kind;
  const char* ice;
  const char* doc;
};

// The table of scc-format(5), written out independently of the implementation's table.
constexpr Single kSingles[] = {
    {TypeKind::Bool, "::armarx::BoolVariantData", "bool"},
    {TypeKind::Int, "::armarx::IntVariantData", "int"},
    {TypeKind::Float, "::armarx::FloatVariantData", "float"},
    {TypeKind::Double, "::armarx::DoubleVariantData", "double"},
    {TypeKind::String, "::armarx::StringVariantData", "string"},
    {TypeKind::Vector3, "::armarx::Vector3Base", "Vector3"},
    {TypeKind::Quaternion, "::armarx::QuaternionBase", "Quaternion"},
    {TypeKind::Pose, "::armarx::PoseBase", "Pose"},
    {TypeKind::FramedPosition, "::armarx::FramedPositionBase", "FramedPosition"},
    {TypeKind::FramedDirection, "::armarx::FramedDirectionBase", "FramedDirection"},
    {TypeKind::FramedOrientation, "::armarx::FramedOrientationBase", "FramedOrientation"},
    {TypeKind::FramedPose, "::armarx::FramedPoseBase", "FramedPose"},
    {TypeKind::Matrix, "::armarx::MatrixFloatBase", "Matrix"},
    {TypeKind::ChannelRef, "::armarx::ChannelRefBase", "ChannelRef"},
    {TypeKind::DatafieldRef, "::armarx::DatafieldRefBase", "DatafieldRef"},
};

class SingleType : public ::testing::TestWithParam<Single> {};

TEST_P(SingleType, ParsesTheIceId) {
  EXPECT_EQ(Type::parse(GetParam().ice), Type::single(GetParam().kind));
}

TEST_P(SingleType, ParsesTheShortName) {
  EXPECT_EQ(Type::parse(GetParam().doc), Type::single(GetParam().kind));
}

TEST_P(SingleType, ParsesTheIceIdWithoutLeadingColons) {
  EXPECT_EQ(Type::parse(std::string(GetParam().ice).substr(2)), Type::single(GetParam().kind));
}

TEST_P(SingleType, NamesItself) {
  Type type = Type::single(GetParam().kind);
  EXPECT_EQ(type.iceId(), GetParam().ice);
  EXPECT_EQ(type.docName(), GetParam().doc);
  EXPECT_EQ(iceIdOf(GetParam().kind), GetParam().ice);
  EXPECT_EQ(docNameOf(GetParam().kind), GetParam().doc);
  EXPECT_FALSE(type.isContainer());
  EXPECT_TRUE(type.valid());
}

TEST_P(SingleType, ListAndMapOfItInEverySpelling) {
  const Single& s = GetParam();
  const Type list{TypeKind::List, s.kind};
  const Type map{TypeKind::Map, s.kind};
  for (std::string inner : {std::string(s.ice), std::string(s.doc)}) {
    EXPECT_EQ(Type::parse("::armarx::SingleTypeVariantListBase(" + inner + ")"), list) << inner;
    EXPECT_EQ(Type::parse("armarx::SingleTypeVariantListBase(" + inner + ")"), list) << inner;
    EXPECT_EQ(Type::parse("List(" + inner + ")"), list) << inner;
    EXPECT_EQ(Type::parse("::armarx::StringValueMapBase(" + inner + ")"), map) << inner;
    EXPECT_EQ(Type::parse("Map(" + inner + ")"), map) << inner;
  }
  EXPECT_EQ(list.iceId(), "::armarx::SingleTypeVariantListBase(" + std::string(s.ice) + ")");
  EXPECT_EQ(list.docName(), "List(" + std::string(s.doc) + ")");
  EXPECT_EQ(map.iceId(), "::armarx::StringValueMapBase(" + std::string(s.ice) + ")");
  EXPECT_EQ(map.docName(), "Map(" + std::string(s.doc) + ")");
  EXPECT_TRUE(list.isContainer());
  EXPECT_TRUE(map.isContainer());
  // What scc writes reads back as the same type.
  EXPECT_EQ(Type::parse(list.iceId()), list);
  EXPECT_EQ(Type::parse(map.docName()), map);
}

INSTANTIATE_TEST_SUITE_P(FormatTable, SingleType, ::testing::ValuesIn(kSingles),
                         [](const auto& p) { return std::string(p.param.doc); });

TEST(Type, SingleKindOfKnowsBothNames) {
  EXPECT_EQ(singleKindOf("::armarx::FloatVariantData"), TypeKind::Float);
  EXPECT_EQ(singleKindOf("float"), TypeKind::Float);
  EXPECT_EQ(singleKindOf("List(float)"), std::nullopt);  // containers are not single kinds
  EXPECT_EQ(singleKindOf("Float"), std::nullopt);
}

TEST(Type, SurroundingSpacesAreIgnored) {
  EXPECT_EQ(Type::parse(" int "), Type::single(TypeKind::Int));
  EXPECT_EQ(Type::parse("List( Vector3 )"), (Type{TypeKind::List, TypeKind::Vector3}));
  EXPECT_EQ(Type::parse("Map (float)"), (Type{TypeKind::Map, TypeKind::Float}));
}

TEST(Type, TheSamplesTypesParse) {
  // Every type attribute that occurs in armarx-samples.
  EXPECT_EQ(Type::parse("::armarx::StringValueMapBase(::armarx::FloatVariantData)"),
            (Type{TypeKind::Map, TypeKind::Float}));
  EXPECT_EQ(Type::parse("::armarx::SingleTypeVariantListBase(::armarx::Vector3Base)"),
            (Type{TypeKind::List, TypeKind::Vector3}));
  EXPECT_EQ(Type::parse("::armarx::ChannelRefBase"), Type::single(TypeKind::ChannelRef));
  EXPECT_EQ(Type::parse("::armarx::FramedPositionBase"), Type::single(TypeKind::FramedPosition));
}

class UnknownType : public ::testing::TestWithParam<const char*> {};

TEST_P(UnknownType, IsInvalid) {
  Type type = Type::parse(GetParam());
  EXPECT_FALSE(type.valid()) << GetParam();
  EXPECT_EQ(type, Type{});
  EXPECT_EQ(type.iceId(), "");
  EXPECT_EQ(type.docName(), "");
}

INSTANTIATE_TEST_SUITE_P(Names, UnknownType,
                         ::testing::Values("", " ", "Int", "INT", "integer", "Vector4",
                                           "::armarx::Vector4Base", "::armarx::IntVariant",
                                           "::IntVariantData", "List", "List()", "List(int",
                                           "List int)", "List(int)x", "Lists(int)", "Set(int)",
                                           "List(List(int))", "Map(Map(float))", "List(Unknown)",
                                           "Map(::armarx::StringValueMapBase(float))", "(int)",
                                           "::armarx::SingleTypeVariantListBase",
                                           "::armarx::StringValueMapBase"));

TEST(Type, ContainerNamesAlone) {
  EXPECT_EQ(iceIdOf(TypeKind::List), "::armarx::SingleTypeVariantListBase");
  EXPECT_EQ(iceIdOf(TypeKind::Map), "::armarx::StringValueMapBase");
  EXPECT_EQ(docNameOf(TypeKind::List), "List");
  EXPECT_EQ(docNameOf(TypeKind::Map), "Map");
  EXPECT_EQ(iceIdOf(TypeKind::Invalid), "");
}

}  // namespace
}  // namespace scc::model
