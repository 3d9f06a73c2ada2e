// The three renderings of diagnostics: compiler-style text (exact format, notes, caret line,
// long lines, summary), JSON and SARIF 2.1.0 (parsed back with nlohmann-json).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "scc/support/DiagnosticPrinter.h"

namespace scc {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;
using ::testing::Not;

class DiagnosticPrinter : public ::testing::Test {
 protected:
  FileId add(std::string path, std::string text) {
    return sources_.addFile(std::move(path), std::move(text));
  }
  SourceLoc at(FileId f, std::uint32_t line, std::uint32_t column) {
    SourceLoc loc{f, line, column, 0};
    return loc;
  }
  std::string text(TextOptions options = {}) {
    std::ostringstream out;
    printText(out, diags_, options);
    return out.str();
  }
  std::string noCaret() {
    TextOptions o;
    o.caret = false;
    return text(o);
  }
  json jsonOutput() {
    std::ostringstream out;
    printJson(out, diags_);
    return json::parse(out.str());
  }
  json sarifOutput() {
    std::ostringstream out;
    printSarif(out, diags_, "9.8.7");
    return json::parse(out.str());
  }

  SourceManager sources_;
  DiagnosticEngine diags_{sources_};
};

TEST_F(DiagnosticPrinter, TextLineFormat) {
  FileId f = add("G/Main.xml", "<State>\n\t<Substates uuid=\"x\"/>\n</State>\n");
  diags_.report(Rule::UuidMalformed, at(f, 2, 19), "uuid 'x' is malformed");
  EXPECT_EQ(noCaret(), "G/Main.xml:2:19: error: uuid 'x' is malformed [SCC1004]\nscc: 1 error\n");
}

TEST_F(DiagnosticPrinter, CaretUnderTheColumnKeepsTabs) {
  FileId f = add("G/Main.xml", "<State>\n\t\t<LocalState name=\"A\" refuuid=\"x\"/>\n</State>\n");
  diags_.report(Rule::LocalStateUnresolved, at(f, 2, 33), "no state");
  EXPECT_EQ(text(),
            "G/Main.xml:2:33: error: no state [SCC1101]\n"
            "\t\t<LocalState name=\"A\" refuuid=\"x\"/>\n"
            "\t\t" +
                std::string(30, ' ') +
                "^\n"
                "scc: 1 error\n");
}

TEST_F(DiagnosticPrinter, NotesWithAndWithoutLocation) {
  FileId a = add("G/A.xml", "<State uuid=\"U\"/>\n");
  FileId b = add("H/B.xml", "<State uuid=\"U\"/>\n");
  diags_.report(Rule::UuidDuplicate, at(a, 1, 14), "same uuid")
      .note(at(b, 1, 14), "the other state is here")
      .note("every state needs its own uuid");
  EXPECT_EQ(text(),
            "G/A.xml:1:14: error: same uuid [SCC1005]\n"
            "<State uuid=\"U\"/>\n" +
                std::string(13, ' ') +
                "^\n"
                "H/B.xml:1:14: note: the other state is here\n"
                "<State uuid=\"U\"/>\n" +
                std::string(13, ' ') +
                "^\n"
                "note: every state needs its own uuid\n"
                "scc: 1 error\n");
}

TEST_F(DiagnosticPrinter, LocationsWithoutLineOrFile) {
  FileId f = add("G/Orphan.xml", "<State/>\n");
  diags_.report(Rule::OrphanStateFile, SourceLoc{f, 0, 0, 0}, "not listed");
  diags_.report(Rule::ProfileUnknown, SourceLoc{}, "--profile 'X' is not defined");
  FileId missing = sources_.addPath("G/Missing.xml");
  diags_.report(Rule::IoUnreadable, SourceLoc{missing, 3, 0, 0}, "cannot read");
  // Sorted by path: the location-less one first.
  EXPECT_EQ(text(),
            "error: --profile 'X' is not defined [SCC1602]\n"
            "G/Missing.xml:3: error: cannot read [SCC0001]\n"
            "G/Orphan.xml: warning: not listed [SCC1003]\n"
            "scc: 2 errors, 1 warning\n");
}

TEST_F(DiagnosticPrinter, SortedByPathLineColumnThenReportOrder) {
  FileId b = add("b.xml", "x\ny\n");
  FileId a = add("a.xml", "x\ny\n");
  diags_.report(Rule::XmlMalformed, at(b, 1, 1), "b1");
  diags_.report(Rule::XmlMalformed, at(a, 2, 1), "a2");
  diags_.report(Rule::XmlMalformed, at(a, 1, 2), "a1c2");
  diags_.report(Rule::XmlMalformed, at(a, 1, 1), "a1c1-first");
  diags_.report(Rule::XmlMalformed, at(a, 1, 1), "a1c1-second");
  std::string out = noCaret();
  std::vector<std::string> order;
  for (const char* m : {"a1c1-first", "a1c1-second", "a1c2", "a2", "b1"})
    order.push_back(m);
  std::size_t pos = 0;
  for (const std::string& m : order) {
    std::size_t found = out.find(m, pos);
    ASSERT_NE(found, std::string::npos) << m << " out of order in\n" << out;
    pos = found;
  }
}

TEST_F(DiagnosticPrinter, SummaryCountsAndPlurals) {
  FileId f = add("f", "x\n");
  EXPECT_EQ(text(), "") << "nothing at all when there are no diagnostics";
  diags_.report(Rule::OrphanStateFile, at(f, 1, 1), "w1");
  EXPECT_THAT(noCaret(), HasSubstr("scc: 1 warning\n"));
  diags_.report(Rule::OrphanStateFile, at(f, 1, 1), "w2");
  EXPECT_THAT(noCaret(), HasSubstr("scc: 2 warnings\n"));
  diags_.report(Rule::XmlMalformed, at(f, 1, 1), "e1");
  EXPECT_THAT(noCaret(), HasSubstr("scc: 1 error, 2 warnings\n"));
  TextOptions noSummary;
  noSummary.summary = false;
  noSummary.caret = false;
  EXPECT_THAT(text(noSummary), Not(HasSubstr("scc:")));
}

TEST_F(DiagnosticPrinter, SeverityOverridesAndWerror) {
  FileId f = add("f", "x\n");
  diags_.overrideSeverity(Rule::RemoteGroupUnresolved, Severity::Warning);
  diags_.report(Rule::RemoteGroupUnresolved, at(f, 1, 1), "unresolved");
  diags_.setWarningsAsErrors(true);
  diags_.report(Rule::OrphanStateFile, at(f, 1, 1), "orphan");
  EXPECT_EQ(noCaret(),
            "f:1:1: warning: unresolved [SCC1102]\n"
            "f:1:1: error: orphan [SCC1003]\n"
            "scc: 1 error, 1 warning\n");
}

// ---------------------------------------------------------------------------------------------
// The caret line of long and odd lines.

TEST_F(DiagnosticPrinter, LongLineIsShownAroundTheColumn) {
  std::string line = std::string(200, 'a') + "X" + std::string(200, 'b');
  FileId f = add("f", line + "\n");
  diags_.report(Rule::XmlMalformed, at(f, 1, 201), "here");
  std::string out = text();
  std::istringstream lines(out);
  std::string header, shown, caret;
  std::getline(lines, header);
  std::getline(lines, shown);
  std::getline(lines, caret);
  EXPECT_EQ(header, "f:1:201: error: here [SCC0002]");
  // 120 characters around the column, marked as cut at both ends.
  EXPECT_EQ(shown, "..." + std::string(60, 'a') + "X" + std::string(59, 'b') + "...");
  EXPECT_EQ(caret.size(), shown.find('X') + 1);
  EXPECT_EQ(caret.back(), '^');
  EXPECT_EQ(shown[caret.size() - 1], 'X');
}

TEST_F(DiagnosticPrinter, LongLineNearItsStartIsCutOnlyAtTheEnd) {
  std::string line = "<State " + std::string(300, 'x');
  FileId f = add("f", line + "\n");
  diags_.report(Rule::XmlMalformed, at(f, 1, 2), "here");
  std::string out = text();
  EXPECT_THAT(out, HasSubstr("\n" + line.substr(0, 120) + "...\n ^\n"));
}

TEST_F(DiagnosticPrinter, LongLineNearItsEndIsCutOnlyAtTheStart) {
  std::string line = std::string(300, 'x') + "<End/>";
  FileId f = add("f", line + "\n");
  diags_.report(Rule::XmlMalformed, at(f, 1, 301), "here");
  std::string out = text();
  std::string tail = line.substr(240);  // 66 characters: the rest of the line, not cut at the end
  EXPECT_THAT(out, HasSubstr("\n..." + tail + "\n"));
  EXPECT_THAT(out, HasSubstr("\n   " + std::string(60, ' ') + "^\n"));
}

TEST_F(DiagnosticPrinter, ALineOfExactlyTheWindowIsNotMarkedAsCut) {
  std::string line(120, 'y');
  FileId f = add("f", line + "\n");
  diags_.report(Rule::XmlMalformed, at(f, 1, 5), "here");
  EXPECT_THAT(text(), HasSubstr("\n" + line + "\n    ^\n"));
}

TEST_F(DiagnosticPrinter, ControlCharactersAndInvalidUtf8AreNotSentToTheTerminal) {
  // Binary garbage must not reach the terminal raw (escape sequences, NULs, broken UTF-8).
  FileId f = add("f", std::string("ab\x1b[2J\x00\xff\xfe", 9) + "cd\n");
  diags_.report(Rule::XmlMalformed, at(f, 1, 10), "here");
  std::string out = text();
  EXPECT_THAT(out, Not(HasSubstr("\x1b")));
  EXPECT_THAT(out, Not(HasSubstr(std::string(1, '\0'))));
  EXPECT_THAT(out, Not(HasSubstr("\xff")));
  EXPECT_THAT(out, HasSubstr("\nab?[2J???cd\n" + std::string(9, ' ') + "^\n"));
}

TEST_F(DiagnosticPrinter, Utf8CharactersTakeOneColumnUnderTheCaret) {
  // "Ärm" has a two-byte Ä: the caret under 'm' (byte column 4) is three characters in.
  FileId f = add("f", "\xc3\x84rm\n");
  diags_.report(Rule::XmlMalformed, at(f, 1, 4), "here");
  EXPECT_THAT(text(), HasSubstr("\n\xc3\x84rm\n  ^\n"));
}

TEST_F(DiagnosticPrinter, ColumnPastTheEndOfTheLine) {
  FileId f = add("f", "abc\n");
  diags_.report(Rule::XmlMalformed, at(f, 1, 4), "end");
  EXPECT_THAT(text(), HasSubstr("\nabc\n   ^\n"));
}

TEST_F(DiagnosticPrinter, NoCaretForAnEmptyOrMissingLine) {
  FileId f = add("f", "abc\n");
  diags_.report(Rule::XmlMalformed, at(f, 2, 1), "after the last line");
  diags_.report(Rule::XmlMalformed, at(f, 9, 1), "no such line");
  EXPECT_EQ(text(),
            "f:2:1: error: after the last line [SCC0002]\n"
            "f:9:1: error: no such line [SCC0002]\n"
            "scc: 2 errors\n");
}

TEST_F(DiagnosticPrinter, Color) {
  FileId f = add("f", "abc\n");
  diags_.report(Rule::XmlMalformed, at(f, 1, 1), "bad");
  TextOptions color;
  color.color = true;
  std::string out = text(color);
  EXPECT_THAT(out, HasSubstr("\x1b[1;31merror: "));
  EXPECT_THAT(out, HasSubstr("\x1b[1;32m^\x1b[0m"));
  EXPECT_THAT(text(), Not(HasSubstr("\x1b")));
}

TEST(DiagnosticFormatLocation, Forms) {
  SourceManager sm;
  FileId f = sm.addFile("p/x.xml", "");
  EXPECT_EQ(formatLocation(sm, SourceLoc{f, 3, 7, 0}), "p/x.xml:3:7");
  EXPECT_EQ(formatLocation(sm, SourceLoc{f, 3, 0, 0}), "p/x.xml:3");
  EXPECT_EQ(formatLocation(sm, SourceLoc{f, 0, 0, 0}), "p/x.xml");
  EXPECT_EQ(formatLocation(sm, SourceLoc{}), "");
}

// ---------------------------------------------------------------------------------------------
// JSON

TEST_F(DiagnosticPrinter, Json) {
  FileId a = add("G/A.xml", "<State uuid=\"U\"/>\n");
  FileId b = add("H/B.xml", "<State uuid=\"U\"/>\n");
  diags_.report(Rule::UuidDuplicate, at(a, 1, 14), "same uuid")
      .note(at(b, 1, 14), "the other state is here")
      .note("a note without place");
  diags_.report(Rule::OrphanStateFile, SourceLoc{b, 0, 0, 0}, "orphan");
  json doc = jsonOutput();
  EXPECT_EQ(doc["errors"], 1);
  EXPECT_EQ(doc["warnings"], 1);
  ASSERT_EQ(doc["diagnostics"].size(), 2U);
  const json& d = doc["diagnostics"][0];
  EXPECT_EQ(d["file"], "G/A.xml");
  EXPECT_EQ(d["line"], 1);
  EXPECT_EQ(d["column"], 14);
  EXPECT_EQ(d["severity"], "error");
  EXPECT_EQ(d["message"], "same uuid");
  EXPECT_EQ(d["rule"], "SCC1005");
  EXPECT_EQ(d["ruleName"], "uuid-duplicate");
  ASSERT_EQ(d["notes"].size(), 2U);
  EXPECT_EQ(d["notes"][0]["file"], "H/B.xml");
  EXPECT_EQ(d["notes"][0]["line"], 1);
  EXPECT_EQ(d["notes"][0]["message"], "the other state is here");
  EXPECT_FALSE(d["notes"][1].contains("file"));
  EXPECT_EQ(d["notes"][1]["message"], "a note without place");
  const json& w = doc["diagnostics"][1];
  EXPECT_EQ(w["file"], "H/B.xml");
  EXPECT_FALSE(w.contains("line")) << "a whole-file diagnostic has no line";
  EXPECT_EQ(w["severity"], "warning");
}

TEST_F(DiagnosticPrinter, JsonWithNoDiagnostics) {
  json doc = jsonOutput();
  EXPECT_TRUE(doc["diagnostics"].is_array());
  EXPECT_TRUE(doc["diagnostics"].empty());
  EXPECT_EQ(doc["errors"], 0);
}

TEST_F(DiagnosticPrinter, JsonAndSarifSurviveInvalidUtf8) {
  // File names on Linux are bytes; a message may quote them. The output must still be JSON.
  FileId f = add("G/\xff\xfe.xml", "x\n");
  diags_.report(Rule::XmlMalformed, at(f, 1, 1), "in '\xc3(' here");
  json doc = jsonOutput();
  ASSERT_EQ(doc["diagnostics"].size(), 1U);
  EXPECT_THAT(doc["diagnostics"][0]["file"].get<std::string>(), HasSubstr("G/"));
  json sarif = sarifOutput();
  EXPECT_EQ(sarif["runs"][0]["results"].size(), 1U);
}

// ---------------------------------------------------------------------------------------------
// SARIF 2.1.0

TEST_F(DiagnosticPrinter, Sarif) {
  FileId a = add("G/A.xml", "<State uuid=\"U\"/>\n");
  FileId b = add("H/B.xml", "<State uuid=\"U\"/>\n");
  diags_.report(Rule::UuidDuplicate, at(a, 1, 14), "same uuid")
      .note(at(b, 1, 14), "the other state is here")
      .note("every state needs its own uuid");
  diags_.report(Rule::OrphanStateFile, SourceLoc{b, 0, 0, 0}, "orphan");
  diags_.report(Rule::ProfileUnknown, SourceLoc{}, "no profile");
  json doc = sarifOutput();
  EXPECT_EQ(doc["version"], "2.1.0");
  EXPECT_EQ(doc["$schema"], "https://json.schemastore.org/sarif-2.1.0.json");
  ASSERT_EQ(doc["runs"].size(), 1U);
  const json& run = doc["runs"][0];
  EXPECT_EQ(run["tool"]["driver"]["name"], "scc");
  EXPECT_EQ(run["tool"]["driver"]["version"], "9.8.7");

  // Every rule is described, in the order ruleIndex refers to.
  const json& rules = run["tool"]["driver"]["rules"];
  ASSERT_EQ(rules.size(), allRules().size());
  for (std::size_t i = 0; i < rules.size(); ++i) {
    EXPECT_EQ(rules[i]["id"], allRules()[i].id);
    EXPECT_EQ(rules[i]["name"], allRules()[i].name);
    EXPECT_FALSE(rules[i]["shortDescription"]["text"].get<std::string>().empty());
    EXPECT_THAT(rules[i]["defaultConfiguration"]["level"].get<std::string>(),
                ::testing::AnyOf("error", "warning", "note"));
  }

  const json& results = run["results"];
  ASSERT_EQ(results.size(), 3U);
  // Sorted as the text output: the location-less one first.
  EXPECT_EQ(results[0]["ruleId"], "SCC1602");
  EXPECT_TRUE(results[0]["locations"].empty());

  const json& r = results[1];
  EXPECT_EQ(r["ruleId"], "SCC1005");
  EXPECT_EQ(r["level"], "error");
  EXPECT_EQ(rules[r["ruleIndex"].get<std::size_t>()]["id"], "SCC1005");
  EXPECT_EQ(r["message"]["text"], "same uuid (every state needs its own uuid)");
  ASSERT_EQ(r["locations"].size(), 1U);
  const json& phys = r["locations"][0]["physicalLocation"];
  EXPECT_EQ(phys["artifactLocation"]["uri"], "G/A.xml");
  EXPECT_EQ(phys["region"]["startLine"], 1);
  EXPECT_EQ(phys["region"]["startColumn"], 14);
  ASSERT_EQ(r["relatedLocations"].size(), 1U);
  EXPECT_EQ(r["relatedLocations"][0]["physicalLocation"]["artifactLocation"]["uri"], "H/B.xml");
  EXPECT_EQ(r["relatedLocations"][0]["message"]["text"], "the other state is here");

  const json& w = results[2];
  EXPECT_EQ(w["level"], "warning");
  EXPECT_EQ(w["locations"][0]["physicalLocation"]["artifactLocation"]["uri"], "H/B.xml");
  EXPECT_FALSE(w["locations"][0]["physicalLocation"].contains("region"));
  EXPECT_FALSE(w.contains("relatedLocations"));
}

}  // namespace
}  // namespace scc
