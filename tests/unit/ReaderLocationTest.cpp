// Where the reader says each element is: the line and column of its '<', found in the text.
// Tags inside comments, CDATA and processing instructions are not elements and must not be
// taken for them (a file often keeps an old version of a substate in a comment).
#include <gtest/gtest.h>

#include "TestSupport.h"
#include "scc/io/XmlReader.h"

namespace scc {
namespace {

struct LineCol {
  std::uint32_t line, column;
  friend bool operator==(const LineCol&, const LineCol&) = default;
  friend std::ostream& operator<<(std::ostream& os, const LineCol& lc) {
    return os << lc.line << ":" << lc.column;
  }
};
LineCol lc(SourceLoc loc) {
  return {loc.line, loc.column};
}

std::shared_ptr<model::State> read(test::Harness& h, const std::string& body) {
  std::string text =
      "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
      "<State version=\"1.2\" name=\"A\" uuid=\"BAD1A2B3-0000-4000-8000-000000000001\">\n" +
      body + "</State>\n";
  auto state = io::readState(h.add("G/A.xml", text), h.sources, h.diags);
  EXPECT_TRUE(state) << ::testing::PrintToString(h.list());
  return state;
}

TEST(ReaderLocation, ElementsAndAttributes) {
  test::Harness h;
  auto state = read(h,
                    "\t<Substates>\n"
                    "\t\t<LocalState name=\"B\" refuuid=\"X\"/>\n"
                    "\t\t<EndState name=\"Done\"\n"
                    "\t\t          event=\"Done\"/>\n"
                    "\t</Substates>\n");
  ASSERT_TRUE(state);
  EXPECT_EQ(lc(state->loc), (LineCol{2, 1}));
  ASSERT_EQ(state->substates.size(), 2U);
  EXPECT_EQ(lc(state->substates[0].loc), (LineCol{4, 3}));
  EXPECT_EQ(lc(h.sources.attributeLoc(state->substates[0].loc, "refuuid")), (LineCol{4, 33}));
  EXPECT_EQ(lc(state->substates[1].loc), (LineCol{5, 3}));
  EXPECT_EQ(lc(h.sources.attributeLoc(state->substates[1].loc, "event")), (LineCol{6, 20}));
}

TEST(ReaderLocation, TagsInACommentAreNotElements) {
  test::Harness h;
  auto state = read(h,
                    "\t<!-- the old version:\n"
                    "\t<Substates>\n"
                    "\t\t<LocalState name=\"B\" refuuid=\"OLD\"/>\n"
                    "\t</Substates>\n"
                    "\t-->\n"
                    "\t<Substates>\n"
                    "\t\t<LocalState name=\"B\" refuuid=\"NEW\"/>\n"
                    "\t</Substates>\n");
  ASSERT_TRUE(state);
  ASSERT_EQ(state->substates.size(), 1U);
  EXPECT_EQ(state->substates[0].refuuid, "NEW");
  EXPECT_EQ(lc(state->substates[0].loc), (LineCol{9, 3}));
}

TEST(ReaderLocation, TagsInCdataAndProcessingInstructionsAreNotElements) {
  test::Harness h;
  auto state = read(h,
                    "\t<?editor <Event name=\"E\"/> ?>\n"
                    "\t<Events>\n"
                    "\t\t<Event name=\"E\">\n"
                    "\t\t\t<Description><![CDATA[<Event name=\"E\"/>]]></Description>\n"
                    "\t\t</Event>\n"
                    "\t\t<Event name=\"F\"/>\n"
                    "\t</Events>\n");
  ASSERT_TRUE(state);
  ASSERT_EQ(state->events.size(), 2U);
  EXPECT_EQ(lc(state->events[0].loc), (LineCol{5, 3}));
  EXPECT_EQ(state->events[0].description, "<Event name=\"E\"/>");
  EXPECT_EQ(lc(state->events[1].loc), (LineCol{8, 3}));
}

TEST(ReaderLocation, ACommentOnTheSameLine) {
  test::Harness h;
  auto state = read(h, "\t<Events><!-- <Event name=\"X\"/> --><Event name=\"Y\"/></Events>\n");
  ASSERT_TRUE(state);
  ASSERT_EQ(state->events.size(), 1U);
  EXPECT_EQ(lc(state->events[0].loc), (LineCol{3, 36}));
}

}  // namespace
}  // namespace scc
