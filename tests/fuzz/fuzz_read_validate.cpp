// libFuzzer target over what `scc validate` and `scc format` do with a file: XML parsing,
// schema validation, model building, the value codec on defaults, condition expressions, the
// canonical writer, every validation rule and the diagnostic printers. See README.md.
//
// The first byte picks what the input is:
//   'G' the rest is a group file     'P' the rest is a profiles file
//   'B' the rest is a bundle (below)  'S' the rest is a state file
//   anything else: the whole input is a state file (so raw files and garbage work as seeds)
// A bundle holds several files, each "\x01<name>\n<contents>", for example a whole sample
// group; files named StatechartProfiles-*.xml go to the package's data folder, the rest into
// the group's folder.
//
// Every input is read twice. In memory, with the readers called directly, where the results are
// checked for properties that must always hold (a value the codec accepts reads back the same
// after encoding, and the validator's fast path never accepts what the codec refuses; parsed
// conditions are well-formed trees; scc format's output is canonical and reads back). And on
// disk as a workspace, because that is how the semantic rules see files: the single file is
// placed into a fixed package with a group, a sibling state and a parent state that uses it as
// a substate, and the whole package is validated, with the options (--profile, the checks of
// scc generate) picked by the input's last byte. Both passes check that every diagnostic points
// into its file; the workspace's are printed as text, JSON and SARIF, and the JSON must parse.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "FuzzChecks.h"
#include "scc/check/Validator.h"
#include "scc/io/Canonical.h"
#include "scc/io/ValueCodec.h"
#include "scc/io/XmlReader.h"
#include "scc/io/XmlWriter.h"
#include "scc/model/ConditionExpression.h"
#include "scc/resolve/Workspace.h"
#include "scc/support/DiagnosticPrinter.h"

namespace {
namespace fs = std::filesystem;

using scc::fuzz::violated;

// ---------------------------------------------------------------------------------------------
// The package on disk, created once and reused by every input (only its files change):
//   <tmp>/P/source/P/statecharts/G/   the group file and its state files
//   <tmp>/P/data/P/                   StatechartProfiles-P.xml

// Child's uuid is 5CC0F022-0000-4000-8000-0000000000C1 and Parent's ...C2 (both in the
// dictionary, so that fuzzed states refer to them).

constexpr std::string_view kProfiles = R"x(<?xml version="1.0" encoding="utf-8"?>
<Profiles>
	<Profile name="Armar3Base">
		<Package name="P"/>
		<Profile name="Armar3Simulation"/>
		<Profile name="Armar3Real"/>
	</Profile>
	<Profile name="TEO">
		<Profile name="TEOSimulation"/>
	</Profile>
</Profiles>
)x";

// A state the fuzzed one can use as a substate (its uuid is in the dictionary).
constexpr std::string_view kChild = R"x(<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Child" uuid="5CC0F022-0000-4000-8000-0000000000C1" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="count" type="::armarx::IntVariantData" docType="int" optional="no">
			<DefaultValue value='{"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":3}}' docValue="3"/>
		</Parameter>
		<Parameter name="target" type="::armarx::Vector3Base" docType="Vector3" optional="no"/>
		<Parameter name="names" type="::armarx::SingleTypeVariantListBase(::armarx::StringVariantData)" docType="List(string)" optional="yes"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="result" type="::armarx::FloatVariantData" docType="float" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates/>
	<Events>
		<Event name="Success"/>
		<Event name="Failure"/>
		<Event name="Timeout"/>
	</Events>
	<Transitions/>
	<Conditions>
		<Condition event="Success" expression="ForceTorqueObserver.forces.TCP_R magnitudeLarger(5.0) &amp;&amp; !KinematicUnitObserver.jointangles.&quot;Elbow L&quot; inrange(-1, $count)"/>
	</Conditions>
	<Timeout event="Timeout" ms="1000"/>
</State>
)x";

struct Folder {
  fs::path root;     // the temp folder
  fs::path package;  // <root>/P, the search root
  fs::path group;    // the group's folder
  fs::path data;     // the profiles' folder
};

const Folder& folder() {
  static const Folder f = [] {
    // A RAM-backed folder when there is one: every input writes a few files.
    std::error_code ec;
    std::string base = std::getenv("SCC_FUZZ_TMPDIR") != nullptr ? std::getenv("SCC_FUZZ_TMPDIR")
                       : fs::is_directory("/dev/shm", ec) && access("/dev/shm", W_OK) == 0
                           ? "/dev/shm"
                           : fs::temp_directory_path().string();
    std::string pattern = base + "/scc-fuzz-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) violated("cannot create a temp folder", pattern);
    Folder made;
    made.root = pattern;
    made.package = made.root / "P";
    made.group = made.package / "source" / "P" / "statecharts" / "G";
    made.data = made.package / "data" / "P";
    fs::create_directories(made.group);
    fs::create_directories(made.data);
    std::atexit([] {
      std::error_code ignored;
      fs::remove_all(folder().root, ignored);
    });
    return made;
  }();
  return f;
}

void writeFile(const fs::path& path, std::string_view contents) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
  if (!out) violated("cannot write a temp file", path.string());
}

// Empties a folder without removing it.
void clearFolder(const fs::path& dir) {
  std::error_code ec;
  for (const auto& item : fs::directory_iterator(dir, ec))
    fs::remove_all(item.path(), ec);
}

std::string xmlEscape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// A file name a fuzzed name may become: letters, digits, '_', '-' and '.', not hidden, short.
bool safeFileName(std::string_view name) {
  if (name.empty() || name.size() > 64 || name[0] == '.') return false;
  for (char c : name) {
    bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
              c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

std::string groupFile(const std::vector<std::string>& stateFiles) {
  std::string out = R"x(<?xml version="1.0" encoding="utf-8"?>
<StatechartGroup name="G" package="P" generateContext="true">
	<Proxies>
		<Proxy value="RobotAPIInterfaces.kinematicUnit"/>
	</Proxies>
	<Configurations>
		<Configuration profileName="Armar3Simulation">ArmarX.GRemoteStateOfferer.KinematicUnitName = Armar3KinematicUnit
</Configuration>
	</Configurations>
)x";
  for (const std::string& f : stateFiles)
    out += "\t<State filename=\"" + xmlEscape(f) + "\" visibility=\"public\"/>\n";
  return out + "</StatechartGroup>\n";
}

// A state that uses `sub` (when it was read) and Child as substates, so that the rules on
// substates, transitions, mappings and required inputs look at the fuzzed state from outside.
std::string parentFile(const scc::model::State* sub) {
  const scc::model::Parameter* in =
      sub != nullptr && !sub->inputs.empty() ? &sub->inputs.front() : nullptr;
  const scc::model::Parameter* outp =
      sub != nullptr && !sub->outputs.empty() ? &sub->outputs.front() : nullptr;
  std::string inType = in != nullptr ? xmlEscape(in->type) : "::armarx::IntVariantData";
  std::string outType = outp != nullptr ? xmlEscape(outp->type) : "::armarx::FloatVariantData";
  std::string s = R"x(<?xml version="1.0" encoding="utf-8"?>
<State version="1.2" name="Parent" uuid="5CC0F022-0000-4000-8000-0000000000C2" width="800" height="600" type="Normal State">
	<InputParameters>
		<Parameter name="pin" type=")x" +
                  inType + R"x(" optional="no"/>
	</InputParameters>
	<OutputParameters>
		<Parameter name="pout" type=")x" +
                  outType + R"x(" optional="no"/>
	</OutputParameters>
	<LocalParameters/>
	<Substates>
		<LocalState name="Child" refuuid="5CC0F022-0000-4000-8000-0000000000C1" left="10" top="10" boundingSquareSize="100"/>
		<EndState name="Success" event="Success" left="300" top="10" boundingSquareSize="100"/>
		<EndState name="Failure" event="Failure" left="300" top="200" boundingSquareSize="100"/>
)x";
  if (sub != nullptr) {
    s += "\t\t<LocalState name=\"Fuzzed\" refuuid=\"" + xmlEscape(sub->uuid) +
         "\" left=\"10\" top=\"200\" boundingSquareSize=\"100\"/>\n";
  }
  s += "\t</Substates>\n\t<Events>\n\t\t<Event name=\"Success\"/>\n\t\t<Event "
       "name=\"Failure\"/>\n\t</Events>\n";
  std::string first = sub != nullptr ? "Fuzzed" : "Child";
  s += "\t<StartState substateName=\"" + first + "\">\n\t\t<ParameterMappings>\n";
  if (in != nullptr) {
    s += "\t\t\t<ParameterMapping sourceType=\"Parent\" from=\"pin\" to=\"" + xmlEscape(in->name) +
         "\"/>\n";
  }
  s += "\t\t</ParameterMappings>\n\t</StartState>\n\t<Transitions>\n";
  s += R"x(		<Transition from="Child" to="Success" eventName="Success">
			<ParameterMappings/>
			<ParameterMappingsToParentsLocal/>
			<ParameterMappingsToParentsOutput>
				<ParameterMapping sourceType="Output" from="result" to="pout"/>
			</ParameterMappingsToParentsOutput>
		</Transition>
)x";
  if (sub != nullptr) {
    // Every event of the fuzzed state leads on (a bounded number of them).
    std::size_t n = 0;
    for (const std::string& event : sub->raisableEvents()) {
      if (++n > 16) break;
      std::string to = n % 2 == 1 ? "Child" : "Success";
      s += "\t\t<Transition from=\"Fuzzed\" to=\"" + to + "\" eventName=\"" + xmlEscape(event) +
           "\">\n";
      s += "\t\t\t<ParameterMappings>\n";
      if (to == "Child") {
        s += "\t\t\t\t<ParameterMapping sourceType=\"Value\" to=\"target\" "
             "value='{\"type\":\"::armarx::SingleVariantBase\",\"variant\":{\"typeName\":\"::"
             "armarx::"
             "Vector3Base\",\"value\":{\"x\":1,\"y\":2,\"z\":3}}}'/>\n";
        if (outp != nullptr) {
          s += "\t\t\t\t<ParameterMapping sourceType=\"Output\" from=\"" + xmlEscape(outp->name) +
               "\" to=\"count\"/>\n";
        }
      }
      s += "\t\t\t</ParameterMappings>\n\t\t\t<ParameterMappingsToParentsLocal/>\n";
      s += "\t\t\t<ParameterMappingsToParentsOutput>\n";
      if (outp != nullptr) {
        s += "\t\t\t\t<ParameterMapping sourceType=\"Output\" from=\"" + xmlEscape(outp->name) +
             "\" to=\"pout\"/>\n";
      }
      s += "\t\t\t</ParameterMappingsToParentsOutput>\n\t\t</Transition>\n";
    }
  }
  return s + "\t</Transitions>\n</State>\n";
}

// ---------------------------------------------------------------------------------------------
// The in-memory pass.

// A diagnostic points into its file: a line that exists, a column on that line (or just past
// its end, as for a file that ends early).
void checkLocation(const scc::SourceManager& sources, scc::SourceLoc loc,
                   const std::string& message) {
  if (!loc.valid() || !loc.hasLine()) return;
  if (loc.file >= sources.fileCount())
    violated("a diagnostic names a file that was never added", message);
  scc::SourceLoc end = sources.locationOf(loc.file, sources.contents(loc.file).size());
  if (loc.line > end.line) {
    violated("a diagnostic points past the last line of its file",
             sources.path(loc.file) + ":" + std::to_string(loc.line) + ": " + message);
  }
  if (loc.column > sources.lineText(loc.file, loc.line).size() + 2) {
    violated("a diagnostic points past the end of its line",
             sources.path(loc.file) + ":" + std::to_string(loc.line) + ":" +
                 std::to_string(loc.column) + ": " + message);
  }
}

void printAll(const scc::DiagnosticEngine& diags) {
  for (const scc::Diagnostic& d : diags.all()) {
    checkLocation(diags.sources(), d.loc, d.message);
    for (const scc::DiagnosticNote& n : d.notes)
      checkLocation(diags.sources(), n.loc, n.message);
  }
  std::ostringstream text;
  scc::TextOptions options;
  scc::printText(text, diags, options);
  options.color = true;
  options.caret = false;
  scc::printText(text, diags, options);
  std::ostringstream json;
  scc::printJson(json, diags);
  if (!nlohmann::json::accept(json.str()))
    violated("--diagnostics-format=json printed invalid JSON", json.str());
  std::ostringstream sarif;
  scc::printSarif(sarif, diags, SCC_VERSION);
  if (!nlohmann::json::accept(sarif.str()))
    violated("--diagnostics-format=sarif printed invalid JSON", sarif.str());
}

void checkDefaults(const std::vector<scc::model::Parameter>& params) {
  for (const scc::model::Parameter& p : params) {
    scc::model::Type type = p.parsedType();
    for (const scc::model::DefaultValue& d : p.defaults) {
      if (type.valid()) scc::fuzz::checkValue(d.value, type);
    }
  }
}

// The in-memory pass over one file's text; returns the state when it is a readable state file.
std::shared_ptr<scc::model::State> readInMemory(std::string_view text, std::string_view name) {
  scc::SourceManager sources;
  scc::DiagnosticEngine diags(sources);
  scc::FileId file = sources.addFile(std::string(name), std::string(text));
  auto root = scc::io::rootElementName(file, sources);
  std::shared_ptr<scc::model::State> state;
  if (root == "StatechartGroup") {
    if (auto group = scc::io::readGroup(file, sources, diags)) (void)scc::io::writeGroup(*group);
  } else if (root == "Profiles") {
    scc::model::ProfileTree tree;
    if (scc::io::readProfiles(file, sources, diags, tree)) {
      (void)scc::io::writeProfiles(tree);
      for (const std::string& p : tree.names())
        (void)tree.lineage(p);
    }
  } else {
    state = scc::io::readState(file, sources, diags);
    if (state) {
      checkDefaults(state->inputs);
      checkDefaults(state->outputs);
      checkDefaults(state->locals);
      for (const scc::model::Condition& c : state->conditions)
        scc::fuzz::checkCondition(c.expression);
      (void)state->raisableEvents();
    }
  }
  // scc format: what it writes is canonical, and it reads back without errors.
  if (auto canonical = scc::io::canonicalText(file, sources, diags)) {
    scc::SourceManager sources2;
    scc::DiagnosticEngine diags2(sources2);
    scc::FileId again = sources2.addFile(std::string(name), *canonical);
    auto twice = scc::io::canonicalText(again, sources2, diags2);
    if (!twice) {
      std::ostringstream why;
      scc::printText(why, diags2, scc::TextOptions{});
      violated("scc format wrote a file it cannot read back", *canonical + "\n" + why.str());
    }
    if (*twice != *canonical)
      violated("scc format is not idempotent", *canonical + "\n----\n" + *twice);
  }
  for (const scc::Diagnostic& d : diags.all()) {
    checkLocation(sources, d.loc, d.message);
    for (const scc::DiagnosticNote& n : d.notes)
      checkLocation(sources, n.loc, n.message);
  }
  // The workspace pass prints in every format; text is enough here (JSON and SARIF are slow).
  std::ostringstream printed;
  scc::printText(printed, diags, scc::TextOptions{});
  return state;
}

// ---------------------------------------------------------------------------------------------
// The workspace pass.

// `variant` picks the options, as scc validate --profile and scc generate would use them.
void validatePackage(unsigned variant) {
  const Folder& f = folder();
  scc::SourceManager sources;
  scc::DiagnosticEngine diags(sources);
  scc::resolve::Workspace ws(sources, diags);
  // One thread: the fuzzer runs on one core, and a run must not depend on scheduling.
  ws.setLoadThreads(1);
  ws.addSearchRoot(f.package);
  ws.load();
  std::vector<const scc::model::Group*> groups = ws.groupsUnder(f.package);
  scc::check::ValidateOptions options;
  switch (variant % 4) {
    case 1:
      options.profile = "Armar3Simulation";
      break;
    case 2:
      options.profile = "TEOSimulation";
      break;
    case 3:
      options.profile = "NoSuchProfile";
      break;
    default:
      break;
  }
  options.generatedCodeOnly = (variant & 4U) != 0;
  scc::check::validate(ws, groups, options);
  printAll(diags);
  // SCC_FUZZ_PRINT=1 shows what scc validate would print, to see what an input reaches.
  static const bool show = std::getenv("SCC_FUZZ_PRINT") != nullptr;
  if (show) scc::printText(std::cerr, diags, scc::TextOptions{});
}

struct Section {
  std::string name;
  std::string_view contents;
};

std::vector<Section> splitBundle(std::string_view data) {
  std::vector<Section> out;
  std::size_t at = data.find('\x01');
  while (at != std::string_view::npos && out.size() < 16) {
    std::size_t nameEnd = data.find('\n', at + 1);
    if (nameEnd == std::string_view::npos) break;
    std::size_t next = data.find('\x01', nameEnd + 1);
    std::string_view contents = data.substr(
        nameEnd + 1, next == std::string_view::npos ? std::string_view::npos : next - nameEnd - 1);
    std::string name(data.substr(at + 1, nameEnd - at - 1));
    if (!safeFileName(name)) name = "f" + std::to_string(out.size()) + ".xml";
    out.push_back({name, contents});
    at = next;
  }
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  const Folder& f = folder();
  std::string_view data(reinterpret_cast<const char*>(bytes), size);
  char mode = 'S';
  if (!data.empty() && (data[0] == 'S' || data[0] == 'G' || data[0] == 'P' || data[0] == 'B')) {
    mode = data[0];
    data.remove_prefix(1);
  }
  clearFolder(f.group);
  clearFolder(f.data);
  switch (mode) {
    case 'S': {
      auto state = readInMemory(data, "Fuzzed.xml");
      // Named after the state, when it can be, so that the group's naming rule passes and the
      // other rules are reached.
      std::string file =
          state && safeFileName(state->name + ".xml") ? state->name + ".xml" : "Fuzzed.xml";
      if (file == "Child.xml" || file == "Parent.xml") file = "Fuzzed.xml";
      writeFile(f.group / file, data);
      writeFile(f.group / "Child.xml", kChild);
      writeFile(f.group / "Parent.xml", parentFile(state.get()));
      writeFile(f.group / "G.scgxml", groupFile({file, "Child.xml", "Parent.xml"}));
      writeFile(f.data / "StatechartProfiles-P.xml", kProfiles);
      break;
    }
    case 'G':
      (void)readInMemory(data, "G.scgxml");
      writeFile(f.group / "G.scgxml", data);
      writeFile(f.group / "Child.xml", kChild);
      writeFile(f.group / "Parent.xml", parentFile(nullptr));
      writeFile(f.data / "StatechartProfiles-P.xml", kProfiles);
      break;
    case 'P':
      (void)readInMemory(data, "StatechartProfiles-P.xml");
      writeFile(f.data / "StatechartProfiles-P.xml", data);
      writeFile(f.group / "Child.xml", kChild);
      writeFile(f.group / "Parent.xml", parentFile(nullptr));
      writeFile(f.group / "G.scgxml", groupFile({"Child.xml", "Parent.xml"}));
      break;
    default:
      for (const Section& s : splitBundle(data)) {
        (void)readInMemory(s.contents, s.name);
        bool profiles = s.name.rfind("StatechartProfiles-", 0) == 0;
        writeFile((profiles ? f.data : f.group) / s.name, s.contents);
      }
      break;
  }
  validatePackage(data.empty() ? 0U : static_cast<unsigned char>(data.back()));
  return 0;
}
