// The pieces of scc test that decide a verdict without running anything: reading a test file,
// comparing values within a tolerance, reading a run's trace (visits, the states active at the
// end), and text that a JUnit report can hold.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "TestSupport.h"
#include "scc/io/XmlReader.h"
#include "scc/io/XmlTextWriter.h"
#include "scc/testing/JUnitReport.h"
#include "scc/testing/RunRecord.h"
#include "scc/testing/ValueMatch.h"

namespace scc {
namespace {
namespace fs = std::filesystem;

TEST(StatechartTestFile, ReadsEveryElementAtItsLine) {
  test::Harness h;
  auto file = io::readTests(h.add("t.sctest.xml",
                                  "<StatechartTests>\n"
                                  "  <PackagePath dir=\"../Skills\"/>\n"
                                  "  <StatechartTest name=\"T\" group=\"G\" state=\"S\" "
                                  "profile=\"P\" robot=\"r.urdf\" singleProcess=\"yes\">\n"
                                  "    <ExpectVisits state=\"S/A\" count=\"2\"/>\n"
                                  "    <Input name=\"n\" value=\"5\"/>\n"
                                  "    <ExpectOutput name=\"o\" value=\"1.5\" tolerance=\"0.1\"/>\n"
                                  "    <ExpectJoint name=\"j\" value=\"-0.5\"/>\n"
                                  "    <ExpectOutcome value=\"timedOut\"/>\n"
                                  "  </StatechartTest>\n"
                                  "</StatechartTests>\n"),
                            h.sources, h.diags);
  ASSERT_TRUE(file) << ::testing::PrintToString(h.list());
  EXPECT_TRUE(h.list().empty());
  ASSERT_EQ(file->packagePath.size(), 1U);
  EXPECT_EQ(file->packagePath[0].dir, "../Skills");
  ASSERT_EQ(file->tests.size(), 1U);
  const model::StatechartTest& t = file->tests[0];
  EXPECT_EQ(t.loc.line, 3U);
  EXPECT_FALSE(t.timeoutMs);  // scc test --timeout-ms then
  EXPECT_EQ(t.profile, "P");
  EXPECT_EQ(t.robot, "r.urdf");
  EXPECT_TRUE(t.singleProcess);
  ASSERT_EQ(t.inputs.size(), 1U);
  EXPECT_EQ(t.inputs[0].loc.line, 5U);
  ASSERT_EQ(t.outputs.size(), 1U);
  EXPECT_DOUBLE_EQ(t.outputs[0].tolerance, 0.1);
  ASSERT_EQ(t.visits.size(), 1U);
  EXPECT_EQ(t.visits[0].count, 2);
  ASSERT_EQ(t.joints.size(), 1U);
  EXPECT_DOUBLE_EQ(t.joints[0].value, -0.5);
  ASSERT_TRUE(t.outcome);
  EXPECT_EQ(t.outcome->name, "timedOut");
}

TEST(StatechartTestFile, SchemaAndDuplicates) {
  test::Harness h;
  EXPECT_FALSE(io::readTests(h.add("a.sctest.xml", "<StatechartTests/>\n"), h.sources, h.diags));
  EXPECT_EQ(h.ids(), std::vector<std::string>{"SCC0005"});
  test::Harness d;
  auto file = io::readTests(d.add("b.sctest.xml",
                                  "<StatechartTests><StatechartTest name=\"T\" group=\"G\" "
                                  "state=\"S\">\n"
                                  "<ExpectEvent name=\"A\"/>\n"
                                  "<ExpectEvent name=\"B\"/>\n"
                                  "</StatechartTest></StatechartTests>\n"),
                            d.sources, d.diags);
  ASSERT_TRUE(file);
  EXPECT_EQ(d.list(), std::vector<std::string>{
                          "3:1 SCC5007 a test has one <ExpectEvent>; this is the second"});
}

TEST(ValueMatch, NumbersWithinTheTolerance) {
  using testing::valuesMatch;
  EXPECT_TRUE(valuesMatch("3", "3", 0));
  EXPECT_TRUE(valuesMatch("900", "900.0", 0));  // an int and a float of the same value
  EXPECT_FALSE(valuesMatch("3", "4", 0));
  EXPECT_TRUE(valuesMatch("1.0", "1.04", 0.05));
  EXPECT_FALSE(valuesMatch("1.0", "1.06", 0.05));
  // Each component of a vector, a list, a map.
  EXPECT_TRUE(valuesMatch(R"({"x":1,"y":2,"z":3})", R"({"z":3.1,"y":1.9,"x":1})", 0.2));
  EXPECT_FALSE(valuesMatch(R"({"x":1,"y":2,"z":3})", R"({"x":1,"y":2,"z":3.5})", 0.2));
  EXPECT_FALSE(valuesMatch(R"({"x":1,"y":2})", R"({"x":1,"y":2,"z":3})", 1));
  EXPECT_TRUE(valuesMatch("[1,2]", "[1.01,1.99]", 0.02));
  EXPECT_FALSE(valuesMatch("[1,2]", "[1,2,3]", 5));
  // Strings and Booleans exactly, whatever the tolerance.
  EXPECT_TRUE(valuesMatch(R"("cube")", R"("cube")", 1));
  EXPECT_FALSE(valuesMatch(R"("cube")", R"("Cube")", 1));
  EXPECT_FALSE(valuesMatch("true", "1", 1));
}

class RunRecordTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("scc-runrecord-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  testing::RunRecord read(const std::string& trace, const std::string& result = "") {
    std::ofstream(dir_ / "trace.jsonl") << trace;
    if (!result.empty()) std::ofstream(dir_ / "result.json") << result;
    return testing::readRunRecord(dir_ / "result.json", dir_ / "trace.jsonl");
  }
  fs::path dir_;
};

std::string entered(const std::string& state) {
  return R"({"kind":"state.entered","state":")" + state + "\"}\n";
}
std::string left(const std::string& state, const std::string& how) {
  return R"({"kind":"state.left","state":")" + state + R"(","how":")" + how + "\"}\n";
}

TEST_F(RunRecordTest, VisitsByPathAndByName) {
  auto r = read(entered("Top") + entered("Top/A") + left("Top/A", "exit") + entered("Top/A") +
                entered("Top/A/B") + left("Top/A/B", "exit") + left("Top/A", "exit") +
                entered("Top/C/B") + left("Top/C/B", "exit") + left("Top", "exit"));
  EXPECT_EQ(testing::countEntries(r, "Top", "A"), 2);
  EXPECT_EQ(testing::countEntries(r, "Top", "Top/A"), 2);
  EXPECT_EQ(testing::countEntries(r, "Top", "A/B"), 1);
  EXPECT_EQ(testing::countEntries(r, "Top", "B"), 2);  // a name: at any depth
  EXPECT_EQ(testing::countEntries(r, "Top", "Top"), 1);
  EXPECT_EQ(testing::countEntries(r, "Top", "D"), 0);
  EXPECT_TRUE(r.activeAtEnd.empty());  // it finished
  EXPECT_FALSE(r.result);
}

TEST_F(RunRecordTest, ActiveAtATimeoutAreTheStatesItBroke) {
  // A substate broken by a transition is not active at the end; the leaves the timeout broke
  // are, innermost only.
  auto r = read(entered("Top") + entered("Top/A") + entered("Top/A/X") + left("Top/A/X", "break") +
                left("Top/A", "exit") +
                R"({"kind":"transition","state":"Top"})"
                "\n" +
                entered("Top/B") + entered("Top/B/Wait") + left("Top/B/Wait", "break") +
                left("Top/B", "break") + left("Top", "break"));
  EXPECT_EQ(r.activeAtEnd, std::vector<std::string>{"Top/B/Wait"});
}

TEST_F(RunRecordTest, ActiveWhenKilledAreTheOpenStates) {
  // A trace cut short: the last line is half written.
  auto r = read(entered("Top") + entered("Top/A") + entered("Top/A/X") + left("Top/A/X", "exit") +
                entered("Top/A/Y") + R"({"kind":"state.ent)");
  EXPECT_EQ(r.activeAtEnd, std::vector<std::string>{"Top/A/Y"});
  EXPECT_EQ(r.traceLines.size(), 6U);
}

TEST_F(RunRecordTest, ResultWithASimulation) {
  auto r = read(entered("Top"), R"({"outcome":"finished","endState":"Done","event":"Success",
    "outputs":{"n":3,"p":{"x":1.5,"y":2,"z":3}},"durationMs":12.5,
    "sim":{"joints":{"j1":0.25},"objects":{"cube":{"x":1,"y":2,"z":3}}}})");
  ASSERT_TRUE(r.result);
  EXPECT_EQ(r.result->endState, "Done");
  EXPECT_EQ(r.result->outputs.at("n"), "3");
  EXPECT_TRUE(testing::valuesMatch(R"({"x":1.5,"y":2,"z":3})", r.result->outputs.at("p"), 0));
  EXPECT_TRUE(r.result->simulated);
  EXPECT_DOUBLE_EQ(r.result->joints.at("j1"), 0.25);
  EXPECT_DOUBLE_EQ(r.result->objects.at("cube")[2], 3);
}

TEST(JUnitText, WhatXmlCannotHoldBecomesAReplacementCharacter) {
  using io::xmlSafeText;
  EXPECT_EQ(xmlSafeText("plain\ttext\n"), "plain\ttext\n");
  EXPECT_EQ(xmlSafeText("caf\xC3\xA9 \xE2\x9C\x93"), "caf\xC3\xA9 \xE2\x9C\x93");  // UTF-8 stays
  EXPECT_EQ(xmlSafeText(std::string("a\0b", 3)),
            "a\xEF\xBF\xBD"
            "b");
  EXPECT_EQ(xmlSafeText("\x1B[31mred"), "\xEF\xBF\xBD[31mred");    // a terminal's colour
  EXPECT_EQ(xmlSafeText("\xFF\xC3"), "\xEF\xBF\xBD\xEF\xBF\xBD");  // not UTF-8
  EXPECT_EQ(xmlSafeText("\xC0\xAF"), "\xEF\xBF\xBD\xEF\xBF\xBD");  // overlong
  EXPECT_EQ(xmlSafeText("\xED\xA0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // surrogate
}

}  // namespace
}  // namespace scc
