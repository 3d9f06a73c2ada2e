// SourceManager: lines, offsets to line:column, and finding an attribute's value in a start
// tag (what puts the caret under the wrong uuid rather than at the element).
#include <gtest/gtest.h>

#include <thread>

#include "scc/support/SourceManager.h"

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

TEST(SourceManager, PathsAndContents) {
  SourceManager sm;
  FileId a = sm.addFile("a.xml", "text");
  FileId b = sm.addPath("missing.xml");
  EXPECT_NE(a, b);
  EXPECT_EQ(sm.path(a), "a.xml");
  EXPECT_EQ(sm.contents(a), "text");
  EXPECT_EQ(sm.path(b), "missing.xml");
  EXPECT_EQ(sm.contents(b), "");
  EXPECT_EQ(sm.fileCount(), 2U);
  EXPECT_EQ(sm.path(kNoFile), "<unknown>");
  EXPECT_EQ(sm.contents(kNoFile), "");
}

TEST(SourceManager, LineText) {
  SourceManager sm;
  FileId f = sm.addFile("f", "first\nsecond\r\n\nlast");
  EXPECT_EQ(sm.lineText(f, 1), "first");
  EXPECT_EQ(sm.lineText(f, 2), "second");  // without the CR of a CRLF
  EXPECT_EQ(sm.lineText(f, 3), "");
  EXPECT_EQ(sm.lineText(f, 4), "last");  // no final line break
  EXPECT_EQ(sm.lineText(f, 5), "");
  EXPECT_EQ(sm.lineText(f, 0), "");
  EXPECT_EQ(sm.lineText(kNoFile, 1), "");
}

TEST(SourceManager, LineTextWithAFinalLineBreak) {
  SourceManager sm;
  FileId f = sm.addFile("f", "a\nb\n");
  EXPECT_EQ(sm.lineText(f, 2), "b");
  EXPECT_EQ(sm.lineText(f, 3), "");  // the empty line after the last break
  EXPECT_EQ(sm.lineText(f, 4), "");
}

TEST(SourceManager, LocationOf) {
  SourceManager sm;
  FileId f = sm.addFile("f", "ab\n\tcd\n\nx");
  EXPECT_EQ(lc(sm.locationOf(f, 0)), (LineCol{1, 1}));
  EXPECT_EQ(lc(sm.locationOf(f, 1)), (LineCol{1, 2}));
  EXPECT_EQ(lc(sm.locationOf(f, 2)), (LineCol{1, 3}));  // the line break itself
  EXPECT_EQ(lc(sm.locationOf(f, 3)), (LineCol{2, 1}));
  EXPECT_EQ(lc(sm.locationOf(f, 4)), (LineCol{2, 2}));  // a tab is one column
  EXPECT_EQ(lc(sm.locationOf(f, 7)), (LineCol{3, 1}));
  EXPECT_EQ(lc(sm.locationOf(f, 8)), (LineCol{4, 1}));
  EXPECT_EQ(sm.locationOf(f, 8).offset, 8U);
  EXPECT_EQ(sm.locationOf(f, 8).file, f);
  // Past the end: clamped to the end.
  EXPECT_EQ(lc(sm.locationOf(f, 1000)), (LineCol{4, 2}));
  EXPECT_EQ(sm.locationOf(f, 1000).offset, 9U);
}

TEST(SourceManager, LocationOfInAnEmptyFile) {
  SourceManager sm;
  FileId f = sm.addFile("f", "");
  EXPECT_EQ(lc(sm.locationOf(f, 0)), (LineCol{1, 1}));
  EXPECT_EQ(lc(sm.locationOf(f, 5)), (LineCol{1, 1}));
  EXPECT_EQ(sm.lineText(f, 1), "");
}

TEST(SourceManager, ColumnsCountBytes) {
  SourceManager sm;
  FileId f = sm.addFile("f", "\xc3\xa4x");  // "äx": ä is two bytes
  EXPECT_EQ(lc(sm.locationOf(f, 2)), (LineCol{1, 3}));
}

TEST(SourceManager, LocationOfUnknownFile) {
  SourceManager sm;
  SourceLoc loc = sm.locationOf(7, 3);
  EXPECT_EQ(loc.file, 7U);
  EXPECT_FALSE(loc.hasLine());
}

// ---------------------------------------------------------------------------------------------
// attributeLoc

class AttributeLoc : public ::testing::Test {
 protected:
  // Registers `text` and returns the location of the element starting at the first '<' after
  // `after` characters.
  SourceLoc element(std::string text, std::size_t after = 0) {
    file_ = sm_.addFile("f.xml", std::move(text));
    return sm_.locationOf(file_, sm_.contents(file_).find('<', after));
  }
  // line:column of the value of `name` (its first character after the quote).
  LineCol value(SourceLoc element, std::string_view name) {
    return lc(sm_.attributeLoc(element, name));
  }

  SourceManager sm_;
  FileId file_ = kNoFile;
};

TEST_F(AttributeLoc, PointsAtTheFirstCharacterOfTheValue) {
  SourceLoc e = element(R"(<State version="1.2" name="Main" uuid="ABC"/>)");
  EXPECT_EQ(value(e, "version"), (LineCol{1, 17}));
  EXPECT_EQ(value(e, "name"), (LineCol{1, 28}));
  EXPECT_EQ(value(e, "uuid"), (LineCol{1, 40}));
}

TEST_F(AttributeLoc, NamesThatAreSuffixesOfOthers) {
  // "uuid" is a suffix of "refuuid" (a real LocalState), "to" of "ato", "from" of "xfrom".
  SourceLoc e = element(R"(<X refuuid="1" uuid="2" ato="3" to="4" xfrom="5" from="6"/>)");
  EXPECT_EQ(value(e, "uuid"), (LineCol{1, 22}));
  EXPECT_EQ(value(e, "refuuid"), (LineCol{1, 13}));
  EXPECT_EQ(value(e, "to"), (LineCol{1, 37}));
  EXPECT_EQ(value(e, "from"), (LineCol{1, 56}));
}

TEST_F(AttributeLoc, NamesThatArePrefixesOfOthers) {
  SourceLoc e = element(R"(<RemoteState proxyName="P" name="N" proxy="X"/>)");
  EXPECT_EQ(value(e, "proxy"), (LineCol{1, 44}));
  EXPECT_EQ(value(e, "name"), (LineCol{1, 34}));
}

TEST_F(AttributeLoc, TheTransitionCase) {
  // A real Transition: "to" must not be found inside "eventName" values or other names.
  SourceLoc e = element("\t\t<Transition from=\"to\" to=\"from\" eventName=\"to=x\"/>", 0);
  EXPECT_EQ(value(e, "from"), (LineCol{1, 21}));
  EXPECT_EQ(value(e, "to"), (LineCol{1, 29}));
  EXPECT_EQ(value(e, "eventName"), (LineCol{1, 46}));
}

TEST_F(AttributeLoc, QuotedValuesMayHoldGreaterThanAndTheOtherQuote) {
  // A '>' inside a value does not end the tag; neither does the other kind of quote.
  SourceLoc e = element(R"(<Condition expression="a > b && c" value='{"x":">"}' event="E"/>)");
  EXPECT_EQ(value(e, "event"), (LineCol{1, 61}));
  EXPECT_EQ(value(e, "value"), (LineCol{1, 43}));
}

TEST_F(AttributeLoc, TextInsideAValueIsNotAnAttribute) {
  SourceLoc e = element(R"(<P docValue="name=x" name="real"/>)");
  EXPECT_EQ(value(e, "name"), (LineCol{1, 28}));
}

TEST_F(AttributeLoc, SpacesAroundTheEqualsSign) {
  SourceLoc e = element("<P a = \"1\"\n   b\n=\n'2'/>");
  EXPECT_EQ(value(e, "a"), (LineCol{1, 9}));
  EXPECT_EQ(value(e, "b"), (LineCol{4, 2}));
}

TEST_F(AttributeLoc, ElementOnALaterLine) {
  SourceLoc e =
      element("<?xml version=\"1.0\"?>\n<Root>\n\t<Parameter name=\"p\" type=\"int\"/>\n", 2);
  e = sm_.locationOf(file_, sm_.contents(file_).find("<Parameter"));
  EXPECT_EQ(value(e, "type"), (LineCol{3, 28}));
}

TEST_F(AttributeLoc, OnlyTheElementsOwnStartTagIsSearched) {
  SourceLoc e = element("<A x=\"1\">\n\t<B name=\"n\"/>\n</A>");
  SourceLoc got = sm_.attributeLoc(e, "name");
  EXPECT_EQ(got.offset, e.offset) << "falls back to the element";
}

TEST_F(AttributeLoc, FallsBackToTheElement) {
  SourceLoc e = element(R"(  <State name="A"/>)");
  EXPECT_EQ(value(e, "uuid"), (LineCol{1, 3}));
  EXPECT_EQ(value(e, ""), (LineCol{1, 3}));
  EXPECT_EQ(value(e, "nam"), (LineCol{1, 3}));
  SourceLoc noLine{file_, 0, 0, 0};
  EXPECT_EQ(lc(sm_.attributeLoc(noLine, "name")), (LineCol{0, 0}));
}

TEST_F(AttributeLoc, AnAttributeWithoutValueAtTheEndOfTheFile) {
  SourceLoc e = element("<State name=");
  SourceLoc got = sm_.attributeLoc(e, "name");
  EXPECT_EQ(got.file, file_);
  EXPECT_LE(got.offset, 12U);
}

TEST_F(AttributeLoc, ContentLoc) {
  SourceLoc e = element("<Configuration profileName=\"Root\">\nArmarX.X = 1\n</Configuration>");
  SourceLoc content = sm_.contentLoc(e);
  EXPECT_EQ(lc(content), (LineCol{1, 35}));
}

TEST(SourceManager, ReferencesStayValidWhileFilesAreAdded) {
  SourceManager sm;
  FileId first = sm.addFile("first", "contents of the first file");
  std::string_view view = sm.contents(first);
  const std::string& path = sm.path(first);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&sm, t] {
      for (int i = 0; i < 250; ++i)
        sm.addFile("f" + std::to_string(t) + "_" + std::to_string(i), std::string(100, 'x'));
    });
  }
  for (auto& th : threads)
    th.join();
  EXPECT_EQ(sm.fileCount(), 1001U);
  EXPECT_EQ(view, "contents of the first file");
  EXPECT_EQ(path, "first");
}

}  // namespace
}  // namespace scc
