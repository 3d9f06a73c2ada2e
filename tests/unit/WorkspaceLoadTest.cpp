// Workspace::load reads group and state files on several threads. Whatever the number of
// threads and however they interleave, the workspace and every diagnostic (text, location,
// notes, severity and their order) must be those of reading the files one after the other.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "scc/check/Validator.h"
#include "scc/resolve/Workspace.h"
#include "scc/support/DiagnosticEngine.h"
#include "scc/support/SourceManager.h"

namespace scc {
namespace {
namespace fs = std::filesystem;

std::string where(const SourceManager& sources, SourceLoc loc) {
  if (!loc.valid()) return "-";
  return sources.path(loc.file) + ":" + std::to_string(loc.line) + ":" +
         std::to_string(loc.column) + "@" + std::to_string(loc.offset);
}

// Everything a load (and a validation of what it loaded) produced, as text.
struct Outcome {
  std::vector<std::string> loaded;     // diagnostics of load(), in report order
  std::vector<std::string> validated;  // every diagnostic after validate(), sorted as printed
  std::vector<std::string> workspace;  // groups, states, uuid index, orphans, failures

  bool operator==(const Outcome&) const = default;
};

std::string describe(const SourceManager& sources, const Diagnostic& d) {
  std::string s = where(sources, d.loc) + " " + std::string(ruleInfo(d.rule).id) + " " +
                  std::to_string(static_cast<int>(d.severity)) + " " + d.message;
  for (const DiagnosticNote& n : d.notes)
    s += "\n  note " + where(sources, n.loc) + " " + n.message;
  return s;
}

Outcome loadAndValidate(const std::vector<fs::path>& roots, unsigned threads, bool werror = false) {
  SourceManager sources;
  DiagnosticEngine diags(sources);
  diags.setWarningsAsErrors(werror);
  diags.overrideSeverity(Rule::RemoteGroupUnresolved, Severity::Warning);
  resolve::Workspace ws(sources, diags);
  ws.setLoadThreads(threads);
  for (const fs::path& r : roots)
    ws.addSearchRoot(r);
  ws.load();
  Outcome out;
  for (const Diagnostic& d : diags.all())
    out.loaded.push_back(describe(sources, d));
  for (const auto& g : ws.groups()) {
    std::string line = "group " + g->name + " " + g->file.string();
    for (const model::StateEntry& e : g->states) {
      line += "\n  " + e.filename + " " +
              (e.state ? e.state->name + " " + e.state->uuid : "(unread)") + " " +
              (e.file == kNoFile ? "-" : sources.path(e.file));
      for (const resolve::StateRef& r : ws.statesWithUuid(e.state ? e.state->uuid : "")) {
        line += " [" + r.group->name + "/" + r.entry->filename + "]";
      }
    }
    line += ws.hasUnreadableStates(*g) ? " unreadable" : "";
    out.workspace.push_back(line);
  }
  for (const auto& g : ws.duplicateGroups())
    out.workspace.push_back("duplicate " + g->file.string());
  for (const resolve::OrphanFile& o : ws.orphans()) {
    out.workspace.push_back("orphan " + o.group->name + " " + sources.path(o.file));
  }
  for (const fs::path& p : ws.groupFilesFound()) {
    out.workspace.push_back("found " + p.string() +
                            (ws.groupFailedToLoad(p.stem().string()) ? " failed" : ""));
  }
  std::vector<const model::Group*> all;
  for (const auto& g : ws.groups())
    all.push_back(g.get());
  check::validate(ws, all, check::ValidateOptions{});
  for (const Diagnostic* d : diags.sorted())
    out.validated.push_back(describe(sources, *d));
  return out;
}

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
}

std::string stateXml(const std::string& name, const std::string& uuid,
                     const std::string& body = "") {
  return "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<State version=\"1.2\" name=\"" + name +
         "\" uuid=\"" + uuid +
         "\" width=\"800\" height=\"600\" type=\"Normal "
         "State\">\n\t<InputParameters>\n\t\t<Parameter "
         "name=\"count\" type=\"::armarx::IntVariantData\" docType=\"int\" "
         "optional=\"no\">\n\t\t\t<DefaultValue "
         "value='{\"type\":\"::armarx::SingleVariantBase\",\"variant\":{\"typeName\":\"::armarx::"
         "IntVariantData\","
         "\"value\":" +
         body +
         "}}' docValue=\"1\"/>\n\t\t</Parameter>\n\t</InputParameters>\n\t<OutputParameters/>\n"
         "\t<LocalParameters/>\n\t<Substates/>\n\t<Events>\n\t\t<Event "
         "name=\"Failure\"/>\n\t</Events>\n"
         "\t<Transitions/>\n</State>\n";
}

// A package of many groups whose files go wrong in every way the reader reports, so that
// threads finish files in varying order and most files report something.
fs::path makeTroubledPackage() {
  fs::path root = fs::temp_directory_path() / ("scc-workspace-load-" + std::to_string(::getpid()));
  fs::remove_all(root);
  for (int g = 0; g < 24; ++g) {
    std::string group = "Group" + std::to_string(g % 20);  // groups 20..23 repeat names: SCC1006
    fs::path dir = root / ("Pkg" + std::to_string(g)) / group;
    std::string listing = "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n<StatechartGroup name=\"" +
                          group + "\" package=\"Pkg\" generateContext=\"true\">\n";
    for (int s = 0; s < 25; ++s) {
      std::string name = "S" + std::to_string(s);
      char uuid[40];
      // Every seventh uuid is shared by all groups: SCC1005 with notes in other files.
      std::snprintf(uuid, sizeof uuid, "5CC0A17E-%04X-4000-8000-%012X", s % 7 == 0 ? 0 : g, s);
      std::string text;
      switch ((g + s) % 9) {
        case 0:
          text = stateXml(name, uuid, "\"not an int\"");
          break;  // SCC1306
        case 1:
          text = stateXml(name, uuid).substr(0, 200);
          break;  // cut short: SCC0002
        case 2:
          text = "<State><Bogus/></State>\n";
          break;  // schema: SCC0005
        case 3:
          text = "<NotAState/>\n";
          break;  // SCC0004
        case 4:
          text = "";
          break;  // empty
        case 5:
          text = "<!DOCTYPE State [<!ENTITY a \"b\">]><State/>\n";
          break;  // DOCTYPE refused
        default:
          text = stateXml(name, uuid, std::to_string(s));
          break;
      }
      if ((g + s) % 11 != 3) write(dir / (name + ".xml"), text);  // else missing: SCC1001
      listing += "\t<State filename=\"" + name + ".xml\"" +
                 (s % 2 == 0 ? " visibility=\"public\"" : "") + "/>\n";
    }
    listing += "\t<State filename=\"S1.xml\"/>\n";          // listed twice: SCC1007
    listing += "\t<State filename=\"../Outside.xml\"/>\n";  // SCC1009
    listing += "</StatechartGroup>\n";
    write(dir / (group + ".scgxml"),
          g == 13 ? listing.substr(0, 120) : listing);  // one broken group file
    write(dir / "Orphan.xml", stateXml("Orphan", "5CC0A17E-FFFF-4000-8000-000000000000"));
  }
  return root;
}

TEST(WorkspaceLoad, ManyThreadsGiveExactlyWhatOneThreadGives) {
  fs::path package = makeTroubledPackage();
  std::vector<fs::path> roots = {package};
  Outcome one = loadAndValidate(roots, 1);
  EXPECT_GT(one.loaded.size(), 100U);
  EXPECT_GT(one.validated.size(), one.loaded.size());
  for (int round = 0; round < 12; ++round) {
    for (unsigned threads : {2U, 3U, 8U}) {
      Outcome many = loadAndValidate(roots, threads);
      ASSERT_EQ(many.loaded, one.loaded) << threads << " threads, round " << round;
      ASSERT_EQ(many.validated, one.validated) << threads << " threads, round " << round;
      ASSERT_EQ(many.workspace, one.workspace) << threads << " threads, round " << round;
    }
  }
  Outcome automatic = loadAndValidate(roots, 0, true);
  EXPECT_EQ(automatic.workspace, one.workspace);
  fs::remove_all(package);
}

TEST(WorkspaceLoad, TheTestCorporaAndSamplesLoadTheSameOnAnyNumberOfThreads) {
  fs::path data = SCC_TEST_DATA_DIR;
  std::vector<fs::path> roots = {data / ".." / ".." / "cli" / "rules" / "data",
                                 data / ".." / ".." / "cli" / "badinput" / "data"};
#ifdef SCC_SAMPLES_DIR
  roots.emplace_back(SCC_SAMPLES_DIR);
#endif
  Outcome one = loadAndValidate(roots, 1);
  EXPECT_GT(one.validated.size(), 50U);
  for (int round = 0; round < 8; ++round) {
    Outcome many = loadAndValidate(roots, round % 2 == 0 ? 2 : 8);
    ASSERT_EQ(many.loaded, one.loaded) << "round " << round;
    ASSERT_EQ(many.validated, one.validated) << "round " << round;
    ASSERT_EQ(many.workspace, one.workspace) << "round " << round;
  }
}

TEST(WorkspaceLoad, AnEmptyPackagePathLoadsNothing) {
  SourceManager sources;
  DiagnosticEngine diags(sources);
  resolve::Workspace ws(sources, diags);
  ws.setLoadThreads(4);
  ws.load();
  EXPECT_TRUE(ws.groups().empty());
  EXPECT_EQ(diags.size(), 0U);
}

TEST(DiagnosticEngine, TakeFromMovesARangeAndAppliesTheSeverityOfTheTarget) {
  SourceManager sources;
  DiagnosticEngine local(sources);
  DiagnosticEngine main(sources);
  main.overrideSeverity(Rule::RemoteGroupUnresolved, Severity::Warning);
  local.report(Rule::XmlMalformed, SourceLoc{}, "first");
  local.report(Rule::RemoteGroupUnresolved, SourceLoc{}, "second").note("a note");
  local.report(Rule::XmlMalformed, SourceLoc{}, "third");
  main.takeFrom(local, 1, 3);
  ASSERT_EQ(main.size(), 2U);
  EXPECT_EQ(main.all()[0].message, "second");
  EXPECT_EQ(main.all()[0].severity, Severity::Warning);
  ASSERT_EQ(main.all()[0].notes.size(), 1U);
  EXPECT_EQ(main.all()[1].message, "third");
  EXPECT_EQ(main.all()[1].severity, Severity::Error);
}

}  // namespace
}  // namespace scc
