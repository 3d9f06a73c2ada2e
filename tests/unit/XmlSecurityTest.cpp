// Hostile XML: entity bombs, external entities (files, URLs), XInclude. Each is refused with a
// diagnostic, quickly, and nothing is ever expanded or fetched: the contents of the files the
// entities name never appear anywhere.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>

#include "TestSupport.h"
#include "scc/io/Canonical.h"
#include "scc/io/XmlReader.h"

namespace scc {
namespace {

using Clock = std::chrono::steady_clock;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr const char* kStateOpen =
    R"(<State version="1.2" name="A" uuid="11111111-2222-3333-4444-555555555555" width="800" height="600" type="Normal State">)";

// A billion laughs: 10 levels of 10 references, 10^10 "lol"s if expanded.
std::string billionLaughs() {
  std::string s =
      "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<!DOCTYPE State [\n <!ENTITY lol0 \"lol\">\n";
  for (int level = 1; level <= 10; ++level) {
    s += " <!ENTITY lol" + std::to_string(level) + " \"";
    for (int i = 0; i < 10; ++i)
      s += "&lol" + std::to_string(level - 1) + ";";
    s += "\">\n";
  }
  s += "]>\n" + std::string(kStateOpen) +
       "\n\t<InputParameters>\n\t\t<Parameter name=\"&lol10;\" type=\"int\"/>\n"
       "\t</InputParameters>&lol10;</State>\n";
  return s;
}

// Everything a diagnostic says, to check that no expanded or fetched text leaked into it.
std::string allText(const test::Harness& h) {
  std::string out;
  for (const Diagnostic& d : h.diags.all()) {
    out += d.message + "\n";
    for (const DiagnosticNote& n : d.notes)
      out += n.message + "\n";
  }
  return out;
}

class XmlSecurity : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("scc-xmlsecurity-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::create_directories(dir_);
    secret_ = dir_ / "secret.txt";
    std::ofstream(secret_) << kSecret;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // Reads `text` as a state file and returns the rule ids reported; checks the time taken.
  std::vector<std::string> readStateIds(const std::string& text) {
    auto start = Clock::now();
    FileId f = h_.add("hostile/A.xml", text);
    auto state = io::readState(f, h_.sources, h_.diags);
    EXPECT_LT(Clock::now() - start, std::chrono::seconds(2)) << "refusing must not take long";
    EXPECT_EQ(state, nullptr);
    EXPECT_THAT(allText(h_), Not(HasSubstr("lollollol")));
    EXPECT_THAT(allText(h_), Not(HasSubstr(kSecret)));
    return h_.ids();
  }

  static constexpr const char* kSecret = "SCC-SECRET-7f3a9 root:x:0:0";
  test::Harness h_;
  std::filesystem::path dir_;
  std::filesystem::path secret_;
};

TEST_F(XmlSecurity, BillionLaughsIsRefusedAtTheDoctype) {
  EXPECT_THAT(readStateIds(billionLaughs()), ElementsAre("SCC0003"));
  const Diagnostic& d = h_.diags.all().front();
  EXPECT_EQ(d.loc.line, 2U);
  EXPECT_EQ(d.loc.column, 1U);
  EXPECT_THAT(d.message, HasSubstr("DOCTYPE declaration for <State> refused"));
  ASSERT_EQ(d.notes.size(), 1U);
  EXPECT_THAT(d.notes[0].message, HasSubstr("remove the <!DOCTYPE"));
}

TEST_F(XmlSecurity, QuadraticBlowupIsRefused) {
  // One entity of 100 kB referenced 10000 times: no nesting, but 1 GB if expanded.
  std::string s = "<?xml version=\"1.0\"?>\n<!DOCTYPE State [<!ENTITY a \"" +
                  std::string(100000, 'a') + "\">]>\n" + kStateOpen;
  for (int i = 0; i < 10000; ++i)
    s += "&a;";
  s += "</State>\n";
  EXPECT_THAT(readStateIds(s), ElementsAre("SCC0003"));
}

TEST_F(XmlSecurity, ExternalFileEntityIsNeverRead) {
  std::string s = "<?xml version=\"1.0\"?>\n<!DOCTYPE State [ <!ENTITY xxe SYSTEM \"file://" +
                  secret_.string() + "\"> ]>\n" + kStateOpen +
                  "\n\t<Events>\n\t\t<Event name=\"&xxe;\"/>\n\t</Events>&xxe;</State>\n";
  EXPECT_THAT(readStateIds(s), ElementsAre("SCC0003"));
}

TEST_F(XmlSecurity, EtcPasswdEntityIsNeverRead) {
  std::string s = std::string(
                      "<?xml version=\"1.0\"?>\n<!DOCTYPE State [ <!ENTITY xxe SYSTEM "
                      "\"file:///etc/passwd\"> ]>\n") +
                  kStateOpen + "&xxe;</State>\n";
  EXPECT_THAT(readStateIds(s), ElementsAre("SCC0003"));
  EXPECT_THAT(allText(h_), Not(HasSubstr("root:")));
}

TEST_F(XmlSecurity, HttpEntityIsNeverFetched) {
  // A fetch would hang on an unroutable address; the test's time limit catches it.
  std::string s = std::string(
                      "<?xml version=\"1.0\"?>\n<!DOCTYPE State [ <!ENTITY xxe SYSTEM "
                      "\"http://10.255.255.1/x\"> ]>\n") +
                  kStateOpen + "&xxe;</State>\n";
  EXPECT_THAT(readStateIds(s), ElementsAre("SCC0003"));
}

TEST_F(XmlSecurity, ParameterEntityIsNeverRead) {
  std::string s = "<?xml version=\"1.0\"?>\n<!DOCTYPE State [ <!ENTITY % ext SYSTEM \"file://" +
                  secret_.string() + "\"> %ext; ]>\n" + kStateOpen + "</State>\n";
  EXPECT_THAT(readStateIds(s), ElementsAre("SCC0003"));
}

TEST_F(XmlSecurity, ExternalDtdIsNeverFetched) {
  std::string s =
      std::string(
          "<?xml version=\"1.0\"?>\n<!DOCTYPE State SYSTEM \"http://10.255.255.1/state.dtd\">\n") +
      kStateOpen + "</State>\n";
  EXPECT_THAT(readStateIds(s), ElementsAre("SCC0003"));
}

TEST_F(XmlSecurity, DoctypeWithoutEntitiesIsRefusedToo) {
  std::string s =
      std::string("<?xml version=\"1.0\"?>\n<!DOCTYPE State>\n") + kStateOpen + "</State>\n";
  EXPECT_THAT(readStateIds(s), ElementsAre("SCC0003"));
}

TEST_F(XmlSecurity, UndeclaredEntityIsMalformedNotExpanded) {
  std::string s = std::string("<?xml version=\"1.0\"?>\n") + kStateOpen + "&xxe;</State>\n";
  EXPECT_THAT(readStateIds(s), ElementsAre("SCC0002"));
  EXPECT_THAT(h_.list().front(), HasSubstr("Entity 'xxe' not defined"));
}

TEST_F(XmlSecurity, XIncludeIsNotProcessed) {
  std::string s = "<?xml version=\"1.0\"?>\n" + std::string(kStateOpen) +
                  "\n\t<xi:include xmlns:xi=\"http://www.w3.org/2001/XInclude\" href=\"" +
                  secret_.string() + "\" parse=\"text\"/>\n</State>\n";
  auto ids = readStateIds(s);
  ASSERT_FALSE(ids.empty());
  EXPECT_EQ(ids.front(), "SCC0005");  // an element the schema does not know, nothing more
}

TEST_F(XmlSecurity, GroupAndProfilesFilesAreProtectedToo) {
  std::string doctype = "<?xml version=\"1.0\"?>\n<!DOCTYPE X [ <!ENTITY xxe SYSTEM \"file://" +
                        secret_.string() + "\"> ]>\n";
  FileId g = h_.add("G.scgxml", doctype + "<StatechartGroup name=\"&xxe;\" package=\"P\"/>\n");
  EXPECT_EQ(io::readGroup(g, h_.sources, h_.diags), nullptr);
  FileId p = h_.add("StatechartProfiles-P.xml",
                    doctype + "<Profiles><Profile name=\"&xxe;\"/></Profiles>\n");
  model::ProfileTree tree;
  EXPECT_FALSE(io::readProfiles(p, h_.sources, h_.diags, tree));
  EXPECT_EQ(tree.names(), std::vector<std::string>{"Root"});
  EXPECT_EQ(h_.ids(), (std::vector<std::string>{"SCC0003", "SCC0003"}));
  EXPECT_THAT(allText(h_), Not(HasSubstr(kSecret)));
}

TEST_F(XmlSecurity, RootElementNameDoesNotExpandEither) {
  // Used to find orphan state files: it must neither hang on a bomb nor read entities.
  auto start = Clock::now();
  FileId bomb = h_.add("bomb.xml", billionLaughs());
  EXPECT_EQ(io::rootElementName(bomb, h_.sources), std::nullopt);
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(2));
  EXPECT_TRUE(h_.diags.all().empty());
}

TEST_F(XmlSecurity, FormatRefusesAndLeavesNothingExpanded) {
  auto start = Clock::now();
  FileId f = h_.add("A.xml", billionLaughs());
  EXPECT_EQ(io::canonicalText(f, h_.sources, h_.diags), std::nullopt);
  EXPECT_LT(Clock::now() - start, std::chrono::seconds(2));
  EXPECT_THAT(h_.ids(), ElementsAre("SCC0003"));
}

TEST_F(XmlSecurity, AGoodFileReadAfterHostileOnesReadsNormally) {
  // The parser may be reused between files: a refusal (which stops the parser midway) must not
  // leak into the next file, and the next DOCTYPE must be refused again.
  readStateIds(billionLaughs());
  FileId good = h_.add("G/Good.xml",
                       "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n" + std::string(kStateOpen) +
                           "\n\t<Events>\n\t\t<Event name=\"Done\"/>\n\t</Events>\n</State>\n");
  auto state = io::readState(good, h_.sources, h_.diags);
  ASSERT_NE(state, nullptr) << ::testing::PrintToString(h_.list());
  ASSERT_EQ(state->events.size(), 1U);
  EXPECT_EQ(state->events[0].name, "Done");
  EXPECT_EQ(state->events[0].loc.line, 4U);
  FileId again = h_.add("G/Again.xml", billionLaughs());
  EXPECT_EQ(io::readState(again, h_.sources, h_.diags), nullptr);
  EXPECT_THAT(h_.ids(), ElementsAre("SCC0003", "SCC0003"));
}

TEST_F(XmlSecurity, DeepNestingIsRefusedNotACrash) {
  // libxml2 limits element depth (without XML_PARSE_HUGE); nothing recurses without bound.
  std::string s = "<?xml version=\"1.0\"?>\n" + std::string(kStateOpen);
  for (int i = 0; i < 100000; ++i)
    s += "<a>";
  for (int i = 0; i < 100000; ++i)
    s += "</a>";
  s += "</State>\n";
  auto ids = readStateIds(s);
  ASSERT_FALSE(ids.empty());
  EXPECT_EQ(ids.front(), "SCC0002");
}

}  // namespace
}  // namespace scc
