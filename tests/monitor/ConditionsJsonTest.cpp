// The conditions as the monitor's page draws them (ConditionsJson.h): each installed condition's
// term as a tree whose nodes carry their values, literals with their datafield, check and
// arguments, and the conditions of a state just left with their last truths for a while.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "scc/monitor/ConditionsJson.h"

namespace scc {
namespace {

using runtime::LocalConditionHandler;
using runtime::ObserverBase;
using runtime::Value;

runtime::ConditionSpec spec(const std::string& expression) {
  auto term = model::parseConditionTerm(expression);
  if (!term) throw std::runtime_error(term.error().message);
  return runtime::ConditionSpec{0, expression, std::move(*term)};
}

struct Handler {
  Handler() {
    kinematic = std::make_shared<ObserverBase>("KinematicUnitObserver");
    angle = kinematic->declare("jointangles", "Elbow L", Value(0.0F));
    handler.addObserver(kinematic);
    owner.statePath = "Wave/Up";
    owner.parameter = [](std::string_view name) -> std::optional<Value> {
      if (name == "target") return Value(1.25F);
      return std::nullopt;
    };
  }
  nlohmann::json json(double keepRemoved = 3.0, std::size_t limit = 100) const {
    return nlohmann::json::parse(monitor::conditionsJson(handler.view(), keepRemoved, limit));
  }
  std::shared_ptr<ObserverBase> kinematic;
  std::uint32_t angle = 0;
  runtime::ConditionOwner owner;
  LocalConditionHandler handler;
};

// User code computes bounds in float (a target less its tolerance) and Term::literal writes them
// with 17 digits: the page shows the float's shortest text, a double's own stays as it is.
TEST(ConditionsJson, AFloatBoundReadsAsTheFloat) {
  Handler h;
  std::string error;
  auto id = h.handler.install(
      spec("KinematicUnitObserver.jointangles.\"Elbow L\" "
           "inrange(-0.5899999737739563, 0.1)"),
      h.owner, [] {}, error);
  ASSERT_NE(id, 0U) << error;
  auto term = h.json()["installed"][0]["term"];
  EXPECT_EQ(term["args"], nlohmann::json::parse(R"(["-0.59", "0.1"])")) << term.dump();
}

TEST(ConditionsJson, NoConditionsIsTwoEmptyLists) {
  Handler h;
  EXPECT_EQ(h.json(), nlohmann::json::parse(R"({"installed": [], "removed": []})"));
}

TEST(ConditionsJson, TheTermIsATreeWithEveryNodesValue) {
  Handler h;
  std::string error;
  const std::string expression =
      "KinematicUnitObserver.jointangles.\"Elbow L\" approx($target, 0.05) || "
      "!(KinematicUnitObserver.jointangles.\"Elbow L\" larger(-1) && "
      "KinematicUnitObserver.jointangles.\"Elbow L\" valid())";
  auto id = h.handler.install(spec(expression), h.owner, [] {}, error);
  ASSERT_NE(id, 0U) << error;
  auto j = h.json();
  ASSERT_EQ(j["installed"].size(), 1U);
  auto c = j["installed"][0];
  EXPECT_EQ(c["id"], id);
  EXPECT_EQ(c["state"], "Wave/Up");
  EXPECT_EQ(c["expression"], expression);
  EXPECT_EQ(c["value"], false);
  EXPECT_EQ(c["fired"], 0);
  EXPECT_FALSE(c.contains("firedAfter"));
  // Elbow L at 0: not near 1.25, larger than -1, valid: false || !(true && true)
  auto term = c["term"];
  EXPECT_EQ(term["op"], "or");
  EXPECT_EQ(term["value"], false);
  ASSERT_EQ(term["children"].size(), 2U);
  auto approx = term["children"][0];
  EXPECT_EQ(approx, nlohmann::json::parse(R"({"op": "literal", "value": false,
      "datafield": "KinematicUnitObserver.jointangles.Elbow L", "check": "approx",
      "args": ["$target = 1.25", "0.05"]})"));
  auto negation = term["children"][1];
  EXPECT_EQ(negation["op"], "not");
  EXPECT_EQ(negation["value"], false);
  auto both = negation["children"][0];
  EXPECT_EQ(both["op"], "and");
  EXPECT_EQ(both["value"], true);
  EXPECT_EQ(both["children"][0]["value"], true);
  EXPECT_EQ(both["children"][0]["args"], nlohmann::json::parse(R"(["-1"])"));
  EXPECT_EQ(both["children"][1]["check"], "valid");
  EXPECT_EQ(both["children"][1]["args"], nlohmann::json::array());

  // The elbow gets to 1.26: approx becomes true (green), the term true; larger(-1) stays true.
  h.kinematic->set(h.angle, Value(1.26F));
  h.kinematic->publish();
  c = h.json()["installed"][0];
  EXPECT_EQ(c["value"], true);
  EXPECT_EQ(c["fired"], 1);
  EXPECT_GE(c["firedAfter"].get<double>(), 0.0);
  EXPECT_EQ(c["term"]["value"], true);
  EXPECT_EQ(c["term"]["children"][0]["value"], true);
  EXPECT_EQ(c["term"]["children"][1]["value"], false);

  // The state is left: gone from "installed", kept in "removed" as it was last.
  h.handler.remove(id);
  j = h.json();
  EXPECT_TRUE(j["installed"].empty());
  ASSERT_EQ(j["removed"].size(), 1U);
  EXPECT_EQ(j["removed"][0]["id"], id);
  EXPECT_EQ(j["removed"][0]["term"]["children"][0]["value"], true);
  EXPECT_TRUE(h.json(-1)["removed"].empty()) << "only those removed in the last keepRemoved s";
}

TEST(ConditionsJson, BeyondTheLimitOnlyHowManyMore) {
  Handler h;
  std::string error;
  for (int k = 0; k < 5; ++k) {
    ASSERT_NE(
        h.handler.install(
            spec("KinematicUnitObserver.jointangles.\"Elbow L\" larger(" + std::to_string(k) + ")"),
            h.owner, [] {}, error),
        0U)
        << error;
  }
  auto j = h.json(3.0, 3);
  EXPECT_EQ(j["installed"].size(), 3U);
  EXPECT_EQ(j["more"], 2);
  EXPECT_EQ(j["installed"][2]["term"]["args"], nlohmann::json::parse(R"(["2"])"));
}

}  // namespace
}  // namespace scc
