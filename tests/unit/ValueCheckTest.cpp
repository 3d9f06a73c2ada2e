// knownValidArmarXValue, the fast path in front of parseArmarXValue for defaults: it may say
// "not known" for anything, but it must never accept what the decoder refuses (else scc
// validate would miss an SCC1306), and it must accept the ordinary values, or it is no help.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "TestSupport.h"
#include "scc/io/XmlReader.h"
#include "scc/json/ValueCodec.h"
#include "scc/support/Files.h"

namespace scc {
namespace {

using model::Type;
using model::TypeKind;

std::string single(std::string_view typeName, std::string_view value) {
  return R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":")" +
         std::string(typeName) + R"(","value":)" + std::string(value) + "}}";
}

std::string list(std::string_view items) {
  return R"({"array":[)" + std::string(items) +
         R"(],"type":"::armarx::SingleTypeVariantListBase"})";
}

std::string map(std::string_view items) {
  return R"({"map":{)" + std::string(items) + R"(},"type":"::armarx::StringValueMapBase"})";
}

bool decodes(std::string_view json, const Type& type) {
  return json::parseArmarXValue(json, type).ok();
}

// The type names every test runs each text against.
const std::vector<std::string>& typeNames() {
  static const std::vector<std::string> names = {"bool",
                                                 "int",
                                                 "float",
                                                 "double",
                                                 "string",
                                                 "Vector3",
                                                 "Quaternion",
                                                 "Pose",
                                                 "FramedPosition",
                                                 "FramedDirection",
                                                 "FramedOrientation",
                                                 "FramedPose",
                                                 "Matrix",
                                                 "ChannelRef",
                                                 "DatafieldRef",
                                                 "List(float)",
                                                 "List(int)",
                                                 "List(string)",
                                                 "List(Vector3)",
                                                 "Map(float)",
                                                 "Map(string)",
                                                 "Map(FramedPose)"};
  return names;
}

// The property itself: known valid implies the decoder accepts it.
void expectNeverAcceptsWhatTheDecoderRefuses(std::string_view json) {
  for (const std::string& name : typeNames()) {
    Type type = Type::parse(name);
    ASSERT_TRUE(type.valid()) << name;
    if (json::knownValidArmarXValue(json, type)) {
      auto v = json::parseArmarXValue(json, type);
      EXPECT_TRUE(v.ok()) << "fast path accepted what the decoder refuses ("
                          << (v.ok() ? "" : v.error().message) << ")\n  as " << name << ": "
                          << json;
    }
  }
}

// Valid values of every kind the fast path handles, in the editor's spelling.
std::vector<std::pair<std::string, std::string>> seeds() {
  return {
      {"bool", single("::armarx::BoolVariantData", "true")},
      {"bool", single("::armarx::BoolVariantData", "false")},
      {"int", single("::armarx::IntVariantData", "-123456789")},
      {"int", single("::armarx::IntVariantData", "0")},
      {"float", single("::armarx::FloatVariantData", "0.9599999785423279")},
      {"float", single("::armarx::FloatVariantData", "-1e-05")},
      {"double", single("::armarx::DoubleVariantData", "2.988")},
      {"double", single("::armarx::DoubleVariantData", "12E+30")},
      {"string", single("::armarx::StringVariantData", R"("Close Preshape")")},
      {"Vector3",
       single("::armarx::Vector3Base", R"({"x":775.0,"y":-2299.0,"z":0.9599999785423279})")},
      {"Quaternion",
       single("::armarx::QuaternionBase", R"({"qw":1.0,"qx":0.0,"qy":0.0,"qz":0.0})")},
      {"Pose", single("::armarx::PoseBase", R"({"qw":1,"qx":0,"qy":0,"qz":0,"x":1,"y":2,"z":3})")},
      {"FramedPosition",
       single("::armarx::FramedPositionBase",
              R"({"agent":"Armar3","frame":"Armar3_Base","x":140.0,"y":170.0,"z":960.0})")},
      {"FramedDirection",
       single("::armarx::FramedDirectionBase", R"({"frame":"Root","x":1,"y":0,"z":0})")},
      {"FramedOrientation", single("::armarx::FramedOrientationBase",
                                   R"({"agent":"A","frame":"F","qw":1,"qx":0,"qy":0,"qz":0})")},
      {"FramedPose",
       single(
           "::armarx::FramedPoseBase",
           R"({"agent":"Armar3","frame":"Root","qw":1.0,"qx":0.0,"qy":0.0,"qz":0.0,"x":1.5,"y":2.5,"z":3.5})")},
      {"ChannelRef",
       single("::armarx::ChannelRefBase", R"({"channelName":"c","observerName":"o"})")},
      {"DatafieldRef", single("::armarx::DatafieldRefBase",
                              R"({"channelName":"c","datafieldName":"d","observerName":"o"})")},
      {"List(string)", list(single("::armarx::StringVariantData", R"("RiceBox")") + "," +
                            single("::armarx::StringVariantData", R"("Grasp0")"))},
      {"List(float)", list(single("::armarx::FloatVariantData", "27.0"))},
      {"List(float)", list("")},
      {"List(Vector3)", list(single("::armarx::Vector3Base", R"({"x":1,"y":2,"z":3})"))},
      {"Map(float)", map(R"("Elbow L":)" + single("::armarx::FloatVariantData", "0.25") +
                         R"(,"Hand":)" + single("::armarx::FloatVariantData", "-1"))},
      {"Map(float)", map("")},
  };
}

TEST(ValueCheck, AcceptsTheOrdinaryValueOfEveryKindItHandles) {
  for (const auto& [type, json] : seeds()) {
    EXPECT_TRUE(decodes(json, Type::parse(type))) << type << ": " << json;
    EXPECT_TRUE(json::knownValidArmarXValue(json, Type::parse(type))) << type << ": " << json;
  }
}

#ifdef SCC_SAMPLES_DIR  // the real samples, where they are
TEST(ValueCheck, AcceptsMostDefaultsOfTheSamplesAndNoneTheDecoderRefuses) {
  int total = 0;
  int known = 0;
  for (const auto& path : test::sampleStatechartFiles()) {
    if (path.extension() != ".xml") continue;
    test::Harness h;
    std::string error;
    auto text = readFile(path, error);
    ASSERT_TRUE(text) << error;
    auto state = io::readState(h.add(path.string(), *text), h.sources, h.diags);
    if (!state) continue;
    for (const auto* params : {&state->inputs, &state->outputs, &state->locals}) {
      for (const model::Parameter& p : *params) {
        for (const model::DefaultValue& d : p.defaults) {
          ++total;
          if (json::knownValidArmarXValue(d.value, p.parsedType())) {
            ++known;
            EXPECT_TRUE(decodes(d.value, p.parsedType())) << path << " " << p.name;
          }
          expectNeverAcceptsWhatTheDecoderRefuses(d.value);
        }
      }
    }
  }
  EXPECT_GE(total, 40);
  EXPECT_GE(known * 10, total * 9) << known << " of " << total;
}
#endif

TEST(ValueCheck, LeavesTheEdgesToTheDecoder) {
  // Each is refused by the fast path (not known); the decoder decides.
  const std::vector<std::pair<std::string, std::string>> notKnown = {
      {"int",
       single("::armarx::IntVariantData", "2147483647")},  // 10 digits: in range, but not evident
      {"int", single("::armarx::IntVariantData", "2147483648")},  // out of range
      {"int", single("::armarx::IntVariantData", "3.0")},         // a whole float
      {"int", single("::armarx::IntVariantData", "1e2")},
      {"float", single("::armarx::FloatVariantData", "1e39")},  // beyond a float
      {"float",
       single("::armarx::FloatVariantData", "1e38")},  // fits, but too close to tell by digits
      {"double", single("::armarx::DoubleVariantData", "1e400")},      // beyond a double
      {"double", single("::armarx::DoubleVariantData", "1e-99999")},   // exponent of five digits
      {"string", single("::armarx::StringVariantData", R"("a\"b")")},  // an escape
      {"string", single("::armarx::StringVariantData", "\"caf\xc3\xa9\"")},          // non-ASCII
      {"string", "\xef\xbb\xbf" + single("::armarx::StringVariantData", R"("x")")},  // BOM
      {"int",
       R"({"type":"::armarx::SingleVariantBase","type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":1}})"},
      {"Map(float)", map(R"("a":)" + single("::armarx::FloatVariantData", "1") + R"(,"a":)" +
                         single("::armarx::FloatVariantData", "2"))},  // a key twice
      {"Matrix", single("::armarx::MatrixFloatBase", R"({"rows":1,"cols":1,"data":[1]})")},
  };
  for (const auto& [type, json] : notKnown) {
    EXPECT_FALSE(json::knownValidArmarXValue(json, Type::parse(type))) << type << ": " << json;
    expectNeverAcceptsWhatTheDecoderRefuses(json);
  }
}

TEST(ValueCheck, RefusesWhatTheDecoderRefuses) {
  const std::vector<std::pair<std::string, std::string>> invalid = {
      {"int", single("::armarx::IntVariantData", "01")},
      {"int", single("::armarx::IntVariantData", "+1")},
      {"int", single("::armarx::IntVariantData", "-")},
      {"int", single("::armarx::IntVariantData", "true")},
      {"float", single("::armarx::FloatVariantData", "1.")},
      {"float", single("::armarx::FloatVariantData", ".5")},
      {"float", single("::armarx::FloatVariantData", "1e")},
      {"float", single("::armarx::FloatVariantData", "\"1\"")},
      {"float", single("::armarx::IntVariantData", "1")},  // typeName of another kind
      {"float", single("::armarx::NoSuchVariantData", "1")},
      {"bool", single("::armarx::BoolVariantData", "1")},
      {"bool", single("::armarx::BoolVariantData", "True")},
      {"string",
       single("::armarx::StringVariantData", "\"tab\there\"")},  // a raw control character
      {"Vector3", single("::armarx::Vector3Base", R"({"x":1,"y":2})")},
      {"Vector3", single("::armarx::Vector3Base", R"({"x":1,"y":2,"z":"3"})")},
      {"FramedPosition", single("::armarx::FramedPositionBase", R"({"x":1,"y":2,"z":3})")},
      {"FramedPosition",
       single("::armarx::FramedPositionBase", R"({"agent":1,"frame":"F","x":1,"y":2,"z":3})")},
      {"ChannelRef", single("::armarx::ChannelRefBase", R"({"observerName":"o"})")},
      {"List(float)", single("::armarx::FloatVariantData", "1")},
      {"List(float)", list(single("::armarx::FloatVariantData", "1") + ",")},
      {"List(float)", list(single("::armarx::IntVariantData", "1"))},
      {"Map(float)", list(single("::armarx::FloatVariantData", "1"))},
      {"float", single("::armarx::FloatVariantData", "1") + " x"},
      {"float", single("::armarx::FloatVariantData", "1") + "}"},
      {"float", ""},
      {"float", "   "},
      {"float", R"({"type":"::armarx::SingleVariantBase"})"},
  };
  for (const auto& [type, json] : invalid) {
    EXPECT_FALSE(decodes(json, Type::parse(type))) << "decoder accepts " << type << ": " << json;
    EXPECT_FALSE(json::knownValidArmarXValue(json, Type::parse(type))) << type << ": " << json;
  }
}

TEST(ValueCheck, WhiteSpaceAndExtraMembersAreAcceptedLikeTheDecoderDoes) {
  std::string spaced =
      " {\n\t\"type\" : \"::armarx::SingleVariantBase\" , \"variant\" : { \"typeName\" : "
      "\"::armarx::Vector3Base\" , \"value\" : { \"x\" : 1 , \"y\" : 2 , \"z\" : 3 , "
      "\"extra\" : [ null , { \"a\" : [ ] } , -0.5e-3 ] } } } \r\n";
  EXPECT_TRUE(decodes(spaced, Type::parse("Vector3")));
  EXPECT_TRUE(json::knownValidArmarXValue(spaced, Type::parse("Vector3")));
}

// Every text one edit away from a valid value: deleted, replaced or inserted characters, run
// against every type. Thousands of near misses of the real shapes.
TEST(ValueCheck, NeverAcceptsANearMissTheDecoderRefuses) {
  const std::string alphabet = R"({}[]",:. -+eE019atfnulx\)";
  std::size_t mutants = 0;
  for (const auto& [type, json] : seeds()) {
    for (std::size_t i = 0; i <= json.size(); ++i) {
      std::vector<std::string> edits;
      if (i < json.size()) edits.push_back(json.substr(0, i) + json.substr(i + 1));
      for (char c : alphabet) {
        if (i < json.size()) edits.push_back(json.substr(0, i) + c + json.substr(i + 1));
        edits.push_back(json.substr(0, i) + c + json.substr(i));
      }
      for (const std::string& m : edits) {
        expectNeverAcceptsWhatTheDecoderRefuses(m);
        ++mutants;
      }
      if (HasFailure()) return;
    }
  }
  EXPECT_GT(mutants, 10000U);
}

}  // namespace
}  // namespace scc
