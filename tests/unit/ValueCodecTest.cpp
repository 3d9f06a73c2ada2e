// The ArmarX JSON encodings of parameter values (scc-format(5), "Types and values"): every type is
// parsed and written, the JSON found in the real samples reads back to the values the editor
// showed (docValue), round trips are exact, and every kind of mistake gives an error that says
// what is wrong.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <bit>
#include <limits>
#include <set>

#include "TestSupport.h"
#include "scc/io/XmlReader.h"
#include "scc/json/ValueCodec.h"
#include "scc/support/Files.h"

namespace scc {
namespace {

using model::Type;
using model::TypeKind;
using model::Value;
using ::testing::HasSubstr;

Type t(std::string_view text) {
  Type type = Type::parse(text);
  EXPECT_TRUE(type.valid()) << text;
  return type;
}

// Parses ArmarX JSON that must be valid; fails the test with the codec's message otherwise.
Value armarx(std::string_view json, std::string_view type) {
  auto v = json::parseArmarXValue(json, t(type));
  EXPECT_TRUE(v.ok()) << (v.ok() ? "" : v.error().message) << "\n  in " << json;
  return v.ok() ? *v : Value();
}

// The error message for JSON that must be refused.
std::string armarxError(std::string_view json, std::string_view type) {
  auto v = json::parseArmarXValue(json, t(type));
  EXPECT_FALSE(v.ok()) << "accepted: " << json << " as " << type << " = "
                       << (v.ok() ? v->toDisplayString() : "");
  return v.ok() ? std::string() : v.error().message;
}

std::string single(std::string_view typeName, std::string_view value) {
  return R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":")" +
         std::string(typeName) + R"(","value":)" + std::string(value) + "}}";
}

// ---------------------------------------------------------------------------------------------
// JSON exactly as the ArmarX editor wrote it in the samples.

TEST(ValueCodecSamples, MapOfFloatWithSpacesInKeys) {
  // StateChartTutorial MainState: a key with a space and 16 significant digits.
  Value v = armarx(
      R"({"map":{"Elbow L":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-0.8000000119209290}}},"type":"::armarx::StringValueMapBase"})",
      "::armarx::StringValueMapBase(::armarx::FloatVariantData)");
  const auto* map = v.get<model::ValueMap>();
  ASSERT_NE(map, nullptr);
  EXPECT_EQ(map->element, TypeKind::Float);
  ASSERT_EQ(map->items.size(), 1U);
  EXPECT_EQ(map->items.at("Elbow L"), Value(-0.8F));
}

TEST(ValueCodecSamples, MapOfFloatKeepsEveryKeyWhateverTheOrder) {
  // TEOWaving: keys not in alphabetical order, integers written as -1 and 0 for floats.
  Value v = armarx(
      R"({"map":{"LeftFrontalShoulder":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-0.72}},"LeftSaggitalShoulder":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.3}},"LeftAxialShoulder":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-0.73}},"LeftFrontalElbow":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":-1}}},"type":"::armarx::StringValueMapBase"})",
      "::armarx::StringValueMapBase(::armarx::FloatVariantData)");
  const auto* map = v.get<model::ValueMap>();
  ASSERT_NE(map, nullptr);
  ASSERT_EQ(map->items.size(), 4U);
  EXPECT_EQ(map->items.at("LeftFrontalShoulder"), Value(-0.72F));
  EXPECT_EQ(map->items.at("LeftSaggitalShoulder"), Value(0.3F));
  EXPECT_EQ(map->items.at("LeftAxialShoulder"), Value(-0.73F));
  EXPECT_EQ(map->items.at("LeftFrontalElbow"), Value(-1.0F));
}

TEST(ValueCodecSamples, ListOfVector3) {
  // PickAndPlaceTutorial: a list with one Vector3 whose z has the editor's double digits.
  Value v = armarx(
      R"({"array":[{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":2930.0,"y":5610.0,"z":2.329999923706055}}}],"type":"::armarx::SingleTypeVariantListBase"})",
      "::armarx::SingleTypeVariantListBase(::armarx::Vector3Base)");
  const auto* list = v.get<model::ValueList>();
  ASSERT_NE(list, nullptr);
  EXPECT_EQ(list->element, TypeKind::Vector3);
  ASSERT_EQ(list->items.size(), 1U);
  EXPECT_EQ(list->items[0], Value(model::Vector3{2930.0F, 5610.0F, 2.33F}));
}

TEST(ValueCodecSamples, FramedPosition) {
  constexpr std::string_view kJson =
      R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FramedPositionBase","value":{"agent":"Armar3","frame":"Armar3_Base","x":150.0,"y":670.0,"z":930.0}}})";
  Value v = armarx(kJson, "::armarx::FramedPositionBase");
  EXPECT_EQ(v, Value(model::FramedPosition{{150, 670, 930}, {"Armar3_Base", "Armar3"}}));
  // scc writes it back exactly as the editor did.
  EXPECT_EQ(json::encodeArmarXValue(v), kJson);
}

TEST(ValueCodecSamples, Int) {
  constexpr std::string_view kJson =
      R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":50000}})";
  Value v = armarx(kJson, "::armarx::IntVariantData");
  EXPECT_EQ(v, Value(std::int32_t{50000}));
  EXPECT_EQ(json::encodeArmarXValue(v), kJson);
}

TEST(ValueCodecSamples, Bool) {
  constexpr std::string_view kTrue =
      R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::BoolVariantData","value":true}})";
  constexpr std::string_view kFalse =
      R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::BoolVariantData","value":false}})";
  EXPECT_EQ(armarx(kTrue, "::armarx::BoolVariantData"), Value(true));
  EXPECT_EQ(armarx(kFalse, "::armarx::BoolVariantData"), Value(false));
  EXPECT_EQ(json::encodeArmarXValue(Value(true)), kTrue);
  EXPECT_EQ(json::encodeArmarXValue(Value(false)), kFalse);
}

TEST(ValueCodecSamples, String) {
  constexpr std::string_view kJson =
      R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"Close Preshape"}})";
  Value v = armarx(kJson, "::armarx::StringVariantData");
  EXPECT_EQ(v, Value(std::string("Close Preshape")));
  EXPECT_EQ(json::encodeArmarXValue(v), kJson);
}

TEST(ValueCodecSamples, Float) {
  Value v = armarx(
      R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.2617999911308289}})",
      "::armarx::FloatVariantData");
  EXPECT_EQ(v, Value(0.2618F));
  // Written with the fewest digits that read back as the same float.
  EXPECT_EQ(
      json::encodeArmarXValue(v),
      R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.2618}})");
}

#ifdef SCC_SAMPLES_DIR  // the real samples, where they are
TEST(ValueCodecSamples, EveryDefaultValueOfEverySampleParsesAsItsParameterType) {
  int checked = 0;
  for (const auto& path : test::sampleStatechartFiles()) {
    if (path.extension() != ".xml") continue;
    test::Harness h;
    std::string error;
    auto text = readFile(path, error);
    ASSERT_TRUE(text) << error;
    auto state = io::readState(h.add(path.string(), *text), h.sources, h.diags);
    ASSERT_TRUE(state) << path;
    for (const auto* list : {&state->inputs, &state->outputs, &state->locals}) {
      for (const model::Parameter& p : *list) {
        for (const model::DefaultValue& d : p.defaults) {
          auto v = json::parseArmarXValue(d.value, p.parsedType());
          EXPECT_TRUE(v.ok()) << path.filename() << " " << p.name << ": "
                              << (v.ok() ? "" : v.error().message);
          if (v.ok()) {
            EXPECT_EQ(v->type(), p.parsedType()) << p.name;
          }
          ++checked;
        }
      }
    }
  }
  EXPECT_GE(checked, 40);  // the samples hold dozens of defaults; none may be skipped silently
}
#endif

// ---------------------------------------------------------------------------------------------
// Every type of scc-format(5): the exact encoding scc writes, and that it reads back.

struct Encoding {
  const char* name;
  const char* type;
  Value value;
  const char* armarxJson;  // what encodeArmarXValue writes
  const char* plainJson;   // what encodePlainValue writes
};

std::vector<Encoding> encodings() {
  model::Matrix m{2, 3, {1, 2, 3, 4, 5, 6.5F}};
  return {
      {"Bool", "bool", Value(true),
       R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::BoolVariantData","value":true}})",
       "true"},
      {"Int", "int", Value(std::int32_t{-42}),
       R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":-42}})",
       "-42"},
      {"Float", "float", Value(0.1F),
       R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.1}})",
       "0.1"},
      {"Double", "double", Value(0.1),
       R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::DoubleVariantData","value":0.1}})",
       "0.1"},
      {"String", "string", Value(std::string("say \"hi\"\n")),
       R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"say \"hi\"\n"}})",
       R"("say \"hi\"\n")"},
      {"Vector3", "Vector3", Value(model::Vector3{1, -2.5F, 3}),
       R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::Vector3Base","value":{"x":1.0,"y":-2.5,"z":3.0}}})",
       R"({"x":1.0,"y":-2.5,"z":3.0})"},
      {"Quaternion", "Quaternion", Value(model::Quaternion{0.5F, 0.5F, -0.5F, 0.5F}),
       R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::QuaternionBase","value":{"qw":0.5,"qx":0.5,"qy":-0.5,"qz":0.5}}})",
       R"({"qw":0.5,"qx":0.5,"qy":-0.5,"qz":0.5})"},
      {"Pose", "Pose", Value(model::Pose{{1, 2, 3}, {1, 0, 0, 0}}),
       R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::PoseBase","value":{"qw":1.0,"qx":0.0,"qy":0.0,"qz":0.0,"x":1.0,"y":2.0,"z":3.0}}})",
       R"({"qw":1.0,"qx":0.0,"qy":0.0,"qz":0.0,"x":1.0,"y":2.0,"z":3.0})"},
      {"FramedPosition", "FramedPosition",
       Value(model::FramedPosition{{150, 670, 930}, {"Armar3_Base", "Armar3"}}),
       R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FramedPositionBase","value":{"agent":"Armar3","frame":"Armar3_Base","x":150.0,"y":670.0,"z":930.0}}})",
       R"({"agent":"Armar3","frame":"Armar3_Base","x":150.0,"y":670.0,"z":930.0})"},
      {"FramedDirection", "FramedDirection",
       Value(model::FramedDirection{{0, 0, 1}, {"Root", "TEO"}}),
       R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FramedDirectionBase","value":{"agent":"TEO","frame":"Root","x":0.0,"y":0.0,"z":1.0}}})",
       R"({"agent":"TEO","frame":"Root","x":0.0,"y":0.0,"z":1.0})"},
      {"FramedOrientation", "FramedOrientation",
       Value(model::FramedOrientation{{1, 0, 0, 0}, {"Hand R", ""}}),
       R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FramedOrientationBase","value":{"agent":"","frame":"Hand R","qw":1.0,"qx":0.0,"qy":0.0,"qz":0.0}}})",
       R"({"agent":"","frame":"Hand R","qw":1.0,"qx":0.0,"qy":0.0,"qz":0.0})"},
      {"FramedPose", "FramedPose",
       Value(model::FramedPose{{{10, 20, 30}, {0, 1, 0, 0}}, {"Global", "Armar3"}}),
       R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FramedPoseBase","value":{"agent":"Armar3","frame":"Global","qw":0.0,"qx":1.0,"qy":0.0,"qz":0.0,"x":10.0,"y":20.0,"z":30.0}}})",
       R"({"agent":"Armar3","frame":"Global","qw":0.0,"qx":1.0,"qy":0.0,"qz":0.0,"x":10.0,"y":20.0,"z":30.0})"},
      {"Matrix", "Matrix", Value(m),
       R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::MatrixFloatBase","value":{"cols":3,"data":[1.0,2.0,3.0,4.0,5.0,6.5],"rows":2}}})",
       R"({"cols":3,"data":[1.0,2.0,3.0,4.0,5.0,6.5],"rows":2})"},
      {"ChannelRef", "ChannelRef", Value(model::ChannelRef{"SystemObserver", "counter1"}),
       R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::ChannelRefBase","value":{"channelName":"counter1","observerName":"SystemObserver"}}})",
       R"({"channelName":"counter1","observerName":"SystemObserver"})"},
      {"DatafieldRef", "DatafieldRef",
       Value(model::DatafieldRef{"ForceTorqueObserver", "forces", "TCP R"}),
       R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::DatafieldRefBase","value":{"channelName":"forces","datafieldName":"TCP R","observerName":"ForceTorqueObserver"}}})",
       R"({"channelName":"forces","datafieldName":"TCP R","observerName":"ForceTorqueObserver"})"},
      {"ListOfInt", "List(int)",
       Value(model::ValueList{TypeKind::Int, {Value(std::int32_t{1}), Value(std::int32_t{2})}}),
       R"({"array":[{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":1}},{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":2}}],"type":"::armarx::SingleTypeVariantListBase"})",
       "[1,2]"},
      {"EmptyListOfString", "List(string)", Value(model::ValueList{TypeKind::String, {}}),
       R"({"array":[],"type":"::armarx::SingleTypeVariantListBase"})", "[]"},
      {"MapOfString", "Map(string)",
       Value(model::ValueMap{TypeKind::String, {{"a b", Value(std::string("x"))}}}),
       R"({"map":{"a b":{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"x"}}},"type":"::armarx::StringValueMapBase"})",
       R"({"a b":"x"})"},
      {"EmptyMapOfFloat", "Map(float)", Value(model::ValueMap{TypeKind::Float, {}}),
       R"({"map":{},"type":"::armarx::StringValueMapBase"})", "{}"},
  };
}

class ValueCodecEncoding : public ::testing::TestWithParam<Encoding> {};

TEST_P(ValueCodecEncoding, WritesTheArmarXEncoding) {
  EXPECT_EQ(json::encodeArmarXValue(GetParam().value), GetParam().armarxJson);
}

TEST_P(ValueCodecEncoding, ParsesTheArmarXEncoding) {
  EXPECT_EQ(armarx(GetParam().armarxJson, GetParam().type), GetParam().value);
}

TEST_P(ValueCodecEncoding, WritesAndParsesThePlainEncoding) {
  EXPECT_EQ(json::encodePlainValue(GetParam().value), GetParam().plainJson);
  auto v = json::parseAnyValue(GetParam().plainJson, t(GetParam().type));
  ASSERT_TRUE(v.ok()) << v.error().message;
  EXPECT_EQ(*v, GetParam().value);
}

TEST_P(ValueCodecEncoding, ParseAnyValueAlsoReadsTheArmarXEncoding) {
  auto v = json::parseAnyValue(GetParam().armarxJson, t(GetParam().type));
  ASSERT_TRUE(v.ok()) << v.error().message;
  EXPECT_EQ(*v, GetParam().value);
}

TEST_P(ValueCodecEncoding, RoundTripsThroughBothEncodings) {
  const Value& value = GetParam().value;
  auto viaArmarX = json::parseArmarXValue(json::encodeArmarXValue(value), value.type());
  ASSERT_TRUE(viaArmarX.ok()) << viaArmarX.error().message;
  EXPECT_EQ(*viaArmarX, value);
  auto viaPlain = json::parseAnyValue(json::encodePlainValue(value), value.type());
  ASSERT_TRUE(viaPlain.ok()) << viaPlain.error().message;
  EXPECT_EQ(*viaPlain, value);
}

INSTANTIATE_TEST_SUITE_P(EveryType, ValueCodecEncoding, ::testing::ValuesIn(encodings()),
                         [](const auto& p) { return std::string(p.param.name); });

TEST(ValueCodec, EncodingsCoverEveryTypeKind) {
  std::set<TypeKind> covered;
  for (const Encoding& e : encodings())
    covered.insert(e.value.kind());
  for (auto k = static_cast<int>(TypeKind::Bool); k <= static_cast<int>(TypeKind::Map); ++k) {
    EXPECT_TRUE(covered.contains(static_cast<TypeKind>(k))) << "no encoding test for kind " << k;
  }
}

TEST(ValueCodec, FloatsRoundTripBitForBit) {
  for (float f : {0.1F, -0.8F, 2.33F, 1e-30F, 3.4028235e38F,
                  std::numeric_limits<float>::denorm_min(), -0.0F}) {
    Value v(f);
    auto back = json::parseArmarXValue(json::encodeArmarXValue(v), Type::single(TypeKind::Float));
    ASSERT_TRUE(back.ok()) << back.error().message;
    ASSERT_NE(back->get<float>(), nullptr);
    EXPECT_EQ(std::bit_cast<std::uint32_t>(*back->get<float>()), std::bit_cast<std::uint32_t>(f))
        << f;
  }
}

TEST(ValueCodec, DoublesRoundTripExactly) {
  for (double d : {0.1, 1.0 / 3.0, 1e300, -2.5e-300}) {
    auto back =
        json::parseArmarXValue(json::encodeArmarXValue(Value(d)), Type::single(TypeKind::Double));
    ASSERT_TRUE(back.ok()) << back.error().message;
    EXPECT_EQ(*back, Value(d));
  }
}

TEST(ValueCodec, IntLimitsAreAccepted) {
  EXPECT_EQ(armarx(single("::armarx::IntVariantData", "2147483647"), "int"),
            Value(std::int32_t{2147483647}));
  EXPECT_EQ(armarx(single("::armarx::IntVariantData", "-2147483648"), "int"),
            Value(std::numeric_limits<std::int32_t>::min()));
}

TEST(ValueCodec, TypeNameWithoutLeadingColonsIsAccepted) {
  EXPECT_EQ(armarx(single("armarx::IntVariantData", "3"), "int"), Value(std::int32_t{3}));
}

TEST(ValueCodec, FrameWithoutAgentIsAccepted) {
  EXPECT_EQ(armarx(single("::armarx::FramedPositionBase", R"({"frame":"Root","x":1,"y":2,"z":3})"),
                   "FramedPosition"),
            Value(model::FramedPosition{{1, 2, 3}, {"Root", ""}}));
}

// ---------------------------------------------------------------------------------------------
// Mistakes: each gives an error that names the problem.

TEST(ValueCodecErrors, TypeNameDiffersFromTheParameterType) {
  std::string e = armarxError(single("::armarx::FloatVariantData", "1.5"), "int");
  EXPECT_THAT(e, HasSubstr("typeName '::armarx::FloatVariantData'"));
  EXPECT_THAT(e, HasSubstr("'::armarx::IntVariantData'"));
}

TEST(ValueCodecErrors, UnknownTypeName) {
  EXPECT_THAT(armarxError(single("::armarx::Vector4Base", "{}"), "Vector3"),
              HasSubstr("unknown typeName '::armarx::Vector4Base'"));
}

TEST(ValueCodecErrors, IntGivenAFraction) {
  EXPECT_THAT(armarxError(single("::armarx::IntVariantData", "1.5"), "int"),
              HasSubstr("expected an integer, found a number"));
}

TEST(ValueCodecErrors, IntOutOfRange) {
  EXPECT_THAT(armarxError(single("::armarx::IntVariantData", "2147483648"), "int"),
              HasSubstr("2147483648 does not fit in an int"));
  EXPECT_THAT(armarxError(single("::armarx::IntVariantData", "-2147483649"), "int"),
              HasSubstr("-2147483649 does not fit in an int"));
}

TEST(ValueCodecErrors, IntTooLargeForSixtyFourBitsIsNotWrappedAround) {
  // 2^64-1 is an unsigned JSON number; read as int64 it would wrap to -1 and be accepted.
  EXPECT_THAT(armarxError(single("::armarx::IntVariantData", "18446744073709551615"), "int"),
              HasSubstr("18446744073709551615 does not fit in an int"));
}

TEST(ValueCodecErrors, IntGivenAHugeWholeFloatIsRefused) {
  // 1e10 is integral but no int holds it (converting it would be undefined behaviour).
  EXPECT_THAT(armarxError(single("::armarx::IntVariantData", "1e10"), "int"),
              HasSubstr("does not fit in an int"));
}

TEST(ValueCodecErrors, FloatOutOfRange) {
  EXPECT_THAT(armarxError(single("::armarx::FloatVariantData", "1e300"), "float"),
              HasSubstr("does not fit in a float"));
}

TEST(ValueCodecErrors, BoolGivenANumber) {
  EXPECT_THAT(armarxError(single("::armarx::BoolVariantData", "1"), "bool"),
              HasSubstr("expected true or false, found an integer"));
}

TEST(ValueCodecErrors, StringGivenANumber) {
  EXPECT_THAT(armarxError(single("::armarx::StringVariantData", "5"), "string"),
              HasSubstr("must be a string"));
}

TEST(ValueCodecErrors, MissingZ) {
  EXPECT_THAT(armarxError(single("::armarx::Vector3Base", R"({"x":1,"y":2})"), "Vector3"),
              HasSubstr("no \"z\""));
}

TEST(ValueCodecErrors, CoordinateGivenAString) {
  EXPECT_THAT(armarxError(single("::armarx::Vector3Base", R"({"x":1,"y":"2","z":3})"), "Vector3"),
              HasSubstr("y must be a number, found a string"));
}

TEST(ValueCodecErrors, MissingFrame) {
  EXPECT_THAT(armarxError(single("::armarx::FramedPoseBase",
                                 R"({"x":1,"y":2,"z":3,"qw":1,"qx":0,"qy":0,"qz":0})"),
                          "FramedPose"),
              HasSubstr("no \"frame\""));
}

TEST(ValueCodecErrors, MissingQuaternionComponent) {
  EXPECT_THAT(
      armarxError(single("::armarx::QuaternionBase", R"({"qw":1,"qx":0,"qy":0})"), "Quaternion"),
      HasSubstr("no \"qz\""));
}

TEST(ValueCodecErrors, MatrixDataOfTheWrongSize) {
  EXPECT_THAT(
      armarxError(single("::armarx::MatrixFloatBase", R"({"rows":2,"cols":2,"data":[1,2,3]})"),
                  "Matrix"),
      HasSubstr("data has 3 numbers, rows*cols is 4"));
}

TEST(ValueCodecErrors, MatrixSizeThatWrapsAroundIsRefused) {
  // 2^32+1 must not be read as 1.
  EXPECT_FALSE(json::parseArmarXValue(single("::armarx::MatrixFloatBase",
                                             R"({"rows":4294967297,"cols":1,"data":[1]})"),
                                      t("Matrix"))
                   .ok());
}

TEST(ValueCodecErrors, DatafieldRefWithoutDatafieldName) {
  EXPECT_THAT(
      armarxError(single("::armarx::DatafieldRefBase", R"({"observerName":"O","channelName":"c"})"),
                  "DatafieldRef"),
      HasSubstr("no \"datafieldName\""));
}

TEST(ValueCodecErrors, ListElementOfTheWrongTypeIsNamedByIndex) {
  std::string json = R"({"array":[)" + single("::armarx::Vector3Base", R"({"x":1,"y":2,"z":3})") +
                     "," + single("::armarx::FloatVariantData", "1.0") +
                     R"(],"type":"::armarx::SingleTypeVariantListBase"})";
  std::string e = armarxError(json, "List(Vector3)");
  EXPECT_THAT(e, HasSubstr("element 1: "));
  EXPECT_THAT(e, HasSubstr("'::armarx::FloatVariantData'"));
}

TEST(ValueCodecErrors, MapValueOfTheWrongTypeIsNamedByKey) {
  std::string json = R"({"map":{"Elbow L":)" + single("::armarx::StringVariantData", R"("x")") +
                     R"(},"type":"::armarx::StringValueMapBase"})";
  EXPECT_THAT(armarxError(json, "Map(float)"), HasSubstr("key 'Elbow L': "));
}

TEST(ValueCodecErrors, SingleValueWhereAListIsExpected) {
  EXPECT_THAT(armarxError(single("::armarx::IntVariantData", "1"), "List(int)"),
              HasSubstr("a list value needs \"type\":\"::armarx::SingleTypeVariantListBase\""));
}

TEST(ValueCodecErrors, ListWhereASingleValueIsExpected) {
  EXPECT_THAT(armarxError(R"({"array":[],"type":"::armarx::SingleTypeVariantListBase"})", "int"),
              HasSubstr("\"type\":\"::armarx::SingleVariantBase\""));
}

TEST(ValueCodecErrors, MapWhereAListIsExpected) {
  EXPECT_THAT(armarxError(R"({"map":{},"type":"::armarx::StringValueMapBase"})", "List(float)"),
              HasSubstr("a list value needs"));
}

TEST(ValueCodecErrors, ArrayIsNotAnArray) {
  EXPECT_THAT(
      armarxError(R"({"array":{},"type":"::armarx::SingleTypeVariantListBase"})", "List(float)"),
      HasSubstr("\"array\" must be an array, found an object"));
}

TEST(ValueCodecErrors, NotAnObject) {
  EXPECT_THAT(armarxError("5", "int"), HasSubstr("must be an object, found an integer"));
}

TEST(ValueCodecErrors, MissingVariant) {
  EXPECT_THAT(armarxError(R"({"type":"::armarx::SingleVariantBase"})", "int"),
              HasSubstr("no \"variant\""));
}

TEST(ValueCodecErrors, UnknownParameterType) {
  auto v = json::parseArmarXValue("5", Type{});
  ASSERT_FALSE(v.ok());
  EXPECT_EQ(v.error().message, "unknown type");
}

TEST(ValueCodecErrors, InvalidJsonGivesTheByteOffset) {
  struct Case {
    std::string_view json;
    std::size_t offset;  // of the byte where the parser saw that the JSON is wrong
  };
  for (const Case& c : {Case{R"({"a":1,})", 7},       // the '}'
                        Case{R"({"type" "x"})", 10},  // the end of the string where ':' belongs
                        Case{R"({"x":tru})", 8},      // the '}' that breaks the literal
                        Case{"[1,2", 4},              // the end of the text
                        Case{"", 0}}) {
    auto v = json::parseArmarXValue(c.json, t("int"));
    ASSERT_FALSE(v.ok()) << c.json;
    EXPECT_THAT(v.error().message, HasSubstr("invalid JSON")) << c.json;
    EXPECT_EQ(v.error().offset, c.offset) << c.json << ": " << v.error().message;
  }
}

TEST(ValueCodecErrors, NumberBeyondADoubleIsInvalidJson) {
  // Found by tests/fuzz: nlohmann-json reports 1e400 as out_of_range, not as a parse error, and
  // scc validate ended with an internal error instead of a diagnostic.
  std::string json = single("::armarx::DoubleVariantData", "1e400");
  auto v = json::parseArmarXValue(json, t("double"));
  ASSERT_FALSE(v.ok());
  EXPECT_THAT(v.error().message, HasSubstr("invalid JSON: the number 1e400 is out of range"));
  EXPECT_EQ(v.error().offset, json.find("1e400"));
  auto plain = json::parseAnyValue("[1, -1e400]", t("List(double)"));
  ASSERT_FALSE(plain.ok());
  EXPECT_THAT(plain.error().message, HasSubstr("-1e400"));
  EXPECT_EQ(plain.error().offset, 4U);
}

TEST(ValueCodecErrors, TrailingGarbageIsInvalidJson) {
  auto v = json::parseArmarXValue(single("::armarx::IntVariantData", "1") + "}", t("int"));
  ASSERT_FALSE(v.ok());
  EXPECT_THAT(v.error().message, HasSubstr("invalid JSON"));
}

// ---------------------------------------------------------------------------------------------
// The plain form (command line, results).

TEST(ValueCodecPlain, Scalars) {
  EXPECT_EQ(*json::parseAnyValue("5", t("int")), Value(std::int32_t{5}));
  EXPECT_EQ(*json::parseAnyValue("5", t("double")), Value(5.0));
  EXPECT_EQ(*json::parseAnyValue("\"text\"", t("string")), Value(std::string("text")));
  EXPECT_EQ(*json::parseAnyValue("false", t("bool")), Value(false));
}

TEST(ValueCodecPlain, ListAndMap) {
  auto list = json::parseAnyValue(R"([{"x":1,"y":2,"z":3}])", t("List(Vector3)"));
  ASSERT_TRUE(list.ok()) << list.error().message;
  EXPECT_EQ(*list, Value(model::ValueList{TypeKind::Vector3, {Value(model::Vector3{1, 2, 3})}}));
  auto map = json::parseAnyValue(R"({"Elbow L": -0.8})", t("Map(float)"));
  ASSERT_TRUE(map.ok()) << map.error().message;
  EXPECT_EQ(*map, Value(model::ValueMap{TypeKind::Float, {{"Elbow L", Value(-0.8F)}}}));
}

TEST(ValueCodecPlain, TypeMismatches) {
  auto v = json::parseAnyValue("1.5", t("int"));
  ASSERT_FALSE(v.ok());
  EXPECT_THAT(v.error().message, HasSubstr("expected an integer"));
  v = json::parseAnyValue("{\"x\":1}", t("List(int)"));
  ASSERT_FALSE(v.ok());
  EXPECT_THAT(v.error().message, HasSubstr("expected a JSON array for List(int), found an object"));
  v = json::parseAnyValue("[1]", t("Map(int)"));
  ASSERT_FALSE(v.ok());
  EXPECT_THAT(v.error().message, HasSubstr("expected a JSON object for Map(int), found an array"));
  v = json::parseAnyValue(R"({"x":1,"y":2})", t("Vector3"));
  ASSERT_FALSE(v.ok());
  EXPECT_THAT(v.error().message, HasSubstr("no \"z\""));
}

TEST(ValueCodecPlain, WrongListElementIsNamedByIndex) {
  auto v = json::parseAnyValue(R"([1, 2, "three"])", t("List(int)"));
  ASSERT_FALSE(v.ok());
  EXPECT_THAT(v.error().message, HasSubstr("element 2: "));
  v = json::parseAnyValue(R"({"a": 1, "b": true})", t("Map(int)"));
  ASSERT_FALSE(v.ok());
  EXPECT_THAT(v.error().message, HasSubstr("key 'b': "));
}

TEST(ValueCodecPlain, InvalidJsonGivesTheByteOffset) {
  auto v = json::parseAnyValue("[1, 2,, 3]", t("List(int)"));
  ASSERT_FALSE(v.ok());
  EXPECT_THAT(v.error().message, HasSubstr("invalid JSON"));
  EXPECT_EQ(v.error().offset, 6U);
}

}  // namespace
}  // namespace scc
