// ext Conditions: the grammar of scc/model/ConditionExpression.h, its errors (with the byte
// offset of the problem) and the evaluation of a term.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "scc/model/ConditionExpression.h"

namespace scc::model {
namespace {

using ::testing::HasSubstr;

ConditionTerm parse(std::string_view text) {
  auto term = parseConditionTerm(text);
  EXPECT_TRUE(term.ok()) << text << ": " << (term.ok() ? "" : term.error().message) << " at "
                         << (term.ok() ? 0 : term.error().offset);
  return term.ok() ? *term : ConditionTerm{};
}

Error parseError(std::string_view text) {
  auto term = parseConditionTerm(text);
  EXPECT_FALSE(term.ok()) << "accepted: " << text;
  return term.ok() ? Error{} : term.error();
}

// The term's structure as text: literals by their datafield, operators in prefix form.
std::string shape(const ConditionTerm& term, std::uint32_t index) {
  const ConditionTerm::Node& n = term.nodes[index];
  switch (n.op) {
    case ConditionTerm::Op::Literal:
      return term.literals[n.literal].field.datafield;
    case ConditionTerm::Op::Not:
      return "!" + shape(term, n.children[0]);
    case ConditionTerm::Op::And:
    case ConditionTerm::Op::Or: {
      std::string s = n.op == ConditionTerm::Op::And ? "and(" : "or(";
      for (std::size_t i = 0; i < n.children.size(); ++i)
        s += (i ? "," : "") + shape(term, n.children[i]);
      return s + ")";
    }
  }
  return "?";
}
std::string shape(std::string_view text) {
  ConditionTerm term = parse(text);
  return term.nodes.empty() ? "" : shape(term, term.root());
}

// Literals a, b, c on observer O, channel c.
constexpr std::string_view kA = "O.c.a valid()";
constexpr std::string_view kB = "O.c.b valid()";
constexpr std::string_view kC = "O.c.c valid()";
std::string expr(std::string_view pattern) {
  std::string out;
  for (char ch : pattern) {
    if (ch == 'a')
      out += kA;
    else if (ch == 'b')
      out += kB;
    else if (ch == 'c')
      out += kC;
    else
      out += ch;
  }
  return out;
}

TEST(ConditionExpression, OneLiteral) {
  ConditionTerm term = parse("ForceTorqueObserver.forces.TCP_R magnitudeLarger(5.0)");
  ASSERT_EQ(term.literals.size(), 1U);
  const Literal& lit = term.literals[0];
  EXPECT_EQ(lit.field.observer, "ForceTorqueObserver");
  EXPECT_EQ(lit.field.channel, "forces");
  EXPECT_EQ(lit.field.datafield, "TCP_R");
  EXPECT_EQ(lit.field.str(), "ForceTorqueObserver.forces.TCP_R");
  EXPECT_EQ(lit.check, CheckKind::MagnitudeLarger);
  ASSERT_EQ(lit.args.size(), 1U);
  EXPECT_EQ(lit.args[0].kind, LiteralArgument::Kind::Number);
  EXPECT_DOUBLE_EQ(lit.args[0].number, 5.0);
  EXPECT_EQ(lit.offset, 0U);
  ASSERT_EQ(term.nodes.size(), 1U);
  EXPECT_EQ(term.nodes[term.root()].op, ConditionTerm::Op::Literal);
}

TEST(ConditionExpression, TheFormatMdExample) {
  constexpr std::string_view kText =
      "ForceTorqueObserver.forces.TCP_R magnitudeLarger(5.0) || ObjectMemoryObserver.hand.pose "
      "poseDistance($object2Pose, 10)";
  ConditionTerm term = parse(kText);
  ASSERT_EQ(term.literals.size(), 2U);
  EXPECT_EQ(term.nodes[term.root()].op, ConditionTerm::Op::Or);
  const Literal& second = term.literals[1];
  EXPECT_EQ(second.field.str(), "ObjectMemoryObserver.hand.pose");
  EXPECT_EQ(second.check, CheckKind::PoseDistance);
  EXPECT_EQ(second.offset, kText.find("ObjectMemoryObserver"));
  ASSERT_EQ(second.args.size(), 2U);
  EXPECT_EQ(second.args[0].kind, LiteralArgument::Kind::Parameter);
  EXPECT_EQ(second.args[0].text, "object2Pose");
  EXPECT_EQ(second.args[1].kind, LiteralArgument::Kind::Number);
  EXPECT_DOUBLE_EQ(second.args[1].number, 10);
}

TEST(ConditionExpression, AndBindsTighterThanOr) {
  EXPECT_EQ(shape(expr("a || b && c")), "or(a,and(b,c))");
  EXPECT_EQ(shape(expr("a && b || c")), "or(and(a,b),c)");
  EXPECT_EQ(shape(expr("a && b && c")), "and(a,b,c)");
  EXPECT_EQ(shape(expr("a || b || c")), "or(a,b,c)");
}

TEST(ConditionExpression, ParenthesesGroup) {
  EXPECT_EQ(shape(expr("(a || b) && c")), "and(or(a,b),c)");
  EXPECT_EQ(shape(expr("a && (b || c)")), "and(a,or(b,c))");
  EXPECT_EQ(shape(expr("((a))")), "a");
  EXPECT_EQ(shape(expr("(a)||(b)")), "or(a,b)");
}

TEST(ConditionExpression, NotBindsTightest) {
  EXPECT_EQ(shape(expr("!a && b")), "and(!a,b)");
  EXPECT_EQ(shape(expr("!(a && b)")), "!and(a,b)");
  EXPECT_EQ(shape(expr("!!a")), "!!a");
  EXPECT_EQ(shape(expr("a || !b && c")), "or(a,and(!b,c))");
  EXPECT_EQ(shape(expr("! a")), "!a");
}

TEST(ConditionExpression, SpacesAreOptionalAroundOperators) {
  EXPECT_EQ(shape(expr("a||b&&c")), "or(a,and(b,c))");
  EXPECT_EQ(shape(expr("  a\t&&\n b  ")), "and(a,b)");
}

TEST(ConditionExpression, QuotedSegmentsMayHoldSpacesAndDots) {
  ConditionTerm term = parse(R"(KinematicUnitObserver."joint angles"."Elbow L" larger(0.5))");
  ASSERT_EQ(term.literals.size(), 1U);
  EXPECT_EQ(term.literals[0].field.observer, "KinematicUnitObserver");
  EXPECT_EQ(term.literals[0].field.channel, "joint angles");
  EXPECT_EQ(term.literals[0].field.datafield, "Elbow L");
  term = parse(R"("My.Observer".c.d updated())");
  ASSERT_EQ(term.literals.size(), 1U);
  EXPECT_EQ(term.literals[0].field.observer, "My.Observer");
}

TEST(ConditionExpression, Arguments) {
  ConditionTerm term = parse(
      R"(O.c.d inrange(-1.5, +2e3) && O.c.e equals("Close Preshape") && O.c.f equals(true) && )"
      R"(O.c.g equals(false) && O.c.h approx($target, 0.01))");
  ASSERT_EQ(term.literals.size(), 5U);
  EXPECT_DOUBLE_EQ(term.literals[0].args[0].number, -1.5);
  EXPECT_DOUBLE_EQ(term.literals[0].args[1].number, 2000);
  EXPECT_EQ(term.literals[1].args[0].kind, LiteralArgument::Kind::String);
  EXPECT_EQ(term.literals[1].args[0].text, "Close Preshape");
  EXPECT_EQ(term.literals[2].args[0].kind, LiteralArgument::Kind::Bool);
  EXPECT_TRUE(term.literals[2].args[0].boolean);
  EXPECT_EQ(term.literals[3].args[0].kind, LiteralArgument::Kind::Bool);
  EXPECT_FALSE(term.literals[3].args[0].boolean);
  EXPECT_EQ(term.literals[4].args[0].kind, LiteralArgument::Kind::Parameter);
  EXPECT_EQ(term.literals[4].args[0].text, "target");
}

struct Check {
  const char* name;
  CheckKind kind;
  std::size_t arity;
};

constexpr Check kChecks[] = {
    {"equals", CheckKind::Equals, 1},
    {"larger", CheckKind::Larger, 1},
    {"smaller", CheckKind::Smaller, 1},
    {"inrange", CheckKind::InRange, 2},
    {"approx", CheckKind::Approx, 2},
    {"magnitudeLarger", CheckKind::MagnitudeLarger, 1},
    {"magnitudeSmaller", CheckKind::MagnitudeSmaller, 1},
    {"poseDistance", CheckKind::PoseDistance, 2},
    {"updated", CheckKind::Updated, 0},
    {"changed", CheckKind::Changed, 0},
    {"valid", CheckKind::Valid, 0},
};

std::string call(const char* check, std::size_t args) {
  std::string s = std::string("O.c.d ") + check + "(";
  for (std::size_t i = 0; i < args; ++i)
    s += (i ? ", " : "") + std::to_string(i + 1);
  return s + ")";
}

class ConditionCheck : public ::testing::TestWithParam<Check> {};

TEST_P(ConditionCheck, NameAndArity) {
  EXPECT_EQ(parseCheckKind(GetParam().name), GetParam().kind);
  EXPECT_EQ(checkKindName(GetParam().kind), GetParam().name);
  EXPECT_EQ(checkArity(GetParam().kind), GetParam().arity);
}

TEST_P(ConditionCheck, TakesExactlyItsArity) {
  const Check& c = GetParam();
  ConditionTerm term = parse(call(c.name, c.arity));
  ASSERT_EQ(term.literals.size(), 1U);
  EXPECT_EQ(term.literals[0].check, c.kind);
  EXPECT_EQ(term.literals[0].args.size(), c.arity);

  std::string suffix = c.arity == 1 ? " argument" : " arguments";
  for (std::size_t wrong : {c.arity + 1, c.arity == 0 ? c.arity + 2 : c.arity - 1}) {
    Error e = parseError(call(c.name, wrong));
    EXPECT_EQ(e.message, "'" + std::string(c.name) + "' takes " + std::to_string(c.arity) + suffix +
                             ", found " + std::to_string(wrong));
    EXPECT_EQ(e.offset, 6U) << "the error points at the check's name";
  }
}

INSTANTIATE_TEST_SUITE_P(EveryCheck, ConditionCheck, ::testing::ValuesIn(kChecks),
                         [](const auto& p) { return std::string(p.param.name); });

TEST(ConditionExpression, ChecksAreCaseSensitive) {
  EXPECT_EQ(parseCheckKind("Valid"), std::nullopt);
  EXPECT_EQ(parseCheckKind("inRange"), std::nullopt);
}

// ---------------------------------------------------------------------------------------------
// Errors and where they are.

struct Bad {
  const char* text;
  std::size_t offset;
  const char* message;  // a part of the message
};

class ConditionError : public ::testing::TestWithParam<Bad> {};

TEST_P(ConditionError, IsReportedAtItsOffset) {
  Error e = parseError(GetParam().text);
  EXPECT_THAT(e.message, HasSubstr(GetParam().message));
  EXPECT_EQ(e.offset, GetParam().offset) << e.message;
}

INSTANTIATE_TEST_SUITE_P(
    Grammar, ConditionError,
    ::testing::Values(
        Bad{"", 0, "the condition is empty"}, Bad{"   ", 3, "the condition is empty"},
        Bad{"O.c valid()", 0, "(three names separated by '.'), found 2 names"},
        Bad{"O valid()", 0, "found 1 name"}, Bad{"O.c.d.e valid()", 0, "found 4 names"},
        Bad{"O.c.d isValid()", 6, "unknown check 'isValid'; the checks are equals, larger"},
        Bad{"O.c.d valid", 11, "expected '(' after 'valid'"},
        Bad{"O.c.d larger(1", 14, "expected ',' or ')'"},
        Bad{"O.c.d larger(1 2)", 15, "expected ',' or ')'"},
        Bad{"O.c.d larger()", 6, "'larger' takes 1 argument, found 0"},
        Bad{"O.c.d larger(abc)", 13,
            "expected a number, a \"string\", true, false or a $parameter"},
        Bad{"O.c.d larger($)", 14, "expected a parameter name after '$'"},
        Bad{"O.c.d equals(\"open)", 13, "unterminated string"},
        Bad{"O.\"c.d valid()", 2, "unterminated quoted name"},
        Bad{"O.\"\".d valid()", 2, "empty quoted name"},
        Bad{"O..d valid()", 2, "expected a name, found '.'"},
        Bad{"O.c.d valid() &&", 16, "expected a name"},
        Bad{"O.c.d valid() ||  ", 18, "expected a name"},
        Bad{"O.c.d valid() O.c.e valid()", 14, "unexpected 'O'; expected '&&', '||' or the end"},
        Bad{"O.c.d valid() & O.c.e valid()", 14, "unexpected '&'"},
        Bad{"O.c.d valid() | O.c.e valid()", 14, "unexpected '|'"},
        Bad{"(O.c.d valid()", 14, "expected ')'"}, Bad{"O.c.d valid())", 13, "unexpected ')'"},
        Bad{"()", 1, "expected a name, found ')'"}, Bad{"!", 1, "expected a name"},
        Bad{"&& O.c.d valid()", 0, "expected a name, found '&'"}));

TEST(ConditionExpression, DeepNestingIsAnErrorNotACrash) {
  // A Condition comes from an XML attribute, which may be megabytes long: the recursive
  // descent must not overflow the stack.
  for (std::string_view open : {"(", "!"}) {
    std::string text;
    for (int i = 0; i < 200000; ++i)
      text += open;
    text += "O.c.d valid()";
    Error e = parseError(text);
    EXPECT_THAT(e.message, HasSubstr("nested too deeply"));
  }
}

TEST(ConditionExpression, ReasonableNestingIsFine) {
  std::string text;
  for (int i = 0; i < 50; ++i)
    text += "!(";
  text += "O.c.d valid()";
  for (int i = 0; i < 50; ++i)
    text += ")";
  ConditionTerm term = parse(text);
  EXPECT_EQ(term.literals.size(), 1U);
  EXPECT_TRUE(term.evaluate({true}));  // an even number of negations
}

// ---------------------------------------------------------------------------------------------
// evaluate()

// The term's value for every combination of its three literals a, b, c (bit 0 = a).
std::string truthTable(std::string_view pattern) {
  ConditionTerm term = parse(expr(pattern));
  std::string out;
  for (int bits = 0; bits < 8; ++bits) {
    std::vector<bool> values;
    for (const Literal& lit : term.literals)
      values.push_back(((bits >> (lit.field.datafield[0] - 'a')) & 1) != 0);
    out += term.evaluate(values) ? '1' : '0';
  }
  return out;
}

TEST(ConditionExpressionEvaluate, Operators) {
  //                          cba: 000 001 010 011 100 101 110 111
  EXPECT_EQ(truthTable("a"), "01010101");
  EXPECT_EQ(truthTable("!a"), "10101010");
  EXPECT_EQ(truthTable("a && b"), "00010001");
  EXPECT_EQ(truthTable("a || b"), "01110111");
  EXPECT_EQ(truthTable("a || b && c"), "01010111");    // a || (b && c)
  EXPECT_EQ(truthTable("(a || b) && c"), "00000111");  // differs from the above
  EXPECT_EQ(truthTable("!a && b"), "00100010");
  EXPECT_EQ(truthTable("!(a && b)"), "11101110");
  EXPECT_EQ(truthTable("a && !b || c"), "01001111");
}

TEST(ConditionExpressionEvaluate, LiteralsAreIndexedInTextOrder) {
  ConditionTerm term = parse(expr("c && !a"));
  ASSERT_EQ(term.literals.size(), 2U);
  EXPECT_EQ(term.literals[0].field.datafield, "c");
  EXPECT_EQ(term.literals[1].field.datafield, "a");
  EXPECT_TRUE(term.evaluate({true, false}));
  EXPECT_FALSE(term.evaluate({true, true}));
}

TEST(ConditionExpressionEvaluate, AnEmptyTermIsFalse) {
  EXPECT_FALSE(ConditionTerm{}.evaluate({}));
}

// ---------------------------------------------------------------------------------------------
// parseDatafieldName (DataField mappings)

TEST(DatafieldName, ThreeSegments) {
  auto d = parseDatafieldName("KinematicUnitObserver.jointangles.\"Elbow L\"");
  ASSERT_TRUE(d);
  EXPECT_EQ(d->observer, "KinematicUnitObserver");
  EXPECT_EQ(d->channel, "jointangles");
  EXPECT_EQ(d->datafield, "Elbow L");
}

TEST(DatafieldName, AnythingElseIsRefused) {
  for (const char* text :
       {"", "A", "A.b", "A.b.c.d", "A.b.c ", "A.b.c valid()", "A..c", "A.b.\"c", "A.b.c)"}) {
    EXPECT_EQ(parseDatafieldName(text), std::nullopt) << text;
  }
}

}  // namespace
}  // namespace scc::model
