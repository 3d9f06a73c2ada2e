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
// the group's folder. A bundle without a group file gets one that lists its state files.
//
// Everything happens in memory (Workspace::addMemoryFile; nothing is written to disk, ~70 times
// faster than writing a package per input). A single file is placed into a fixed package with
// a group, a sibling state and a parent state that uses it as a substate (a state file is read
// on its own first, to name it and to fit the parent to its parameters), and the whole package
// is validated, with the options (--profile, the checks of scc generate, the diagnostic
// formats, scc format's check) picked by the input's last byte and its size. Then properties
// that must always hold are checked on what was read: a value the codec accepts reads back the
// same after encoding, and the validator's fast path never accepts what the codec refuses;
// parsed conditions are well-formed trees; the writers take every model the readers build;
// every diagnostic points into its file; scc format's output is canonical and reads back.
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <libxml/xmlerror.h>

#include "FuzzChecks.h"
#include "FuzzDiagnostics.h"
#include "scc/check/Validator.h"
#include "scc/io/Canonical.h"
#include "scc/io/XmlReader.h"
#include "scc/io/XmlWriter.h"
#include "scc/json/ValueCodec.h"
#include "scc/model/ConditionExpression.h"
#include "scc/resolve/Workspace.h"

namespace {
namespace fs = std::filesystem;

using scc::fuzz::violated;

// ---------------------------------------------------------------------------------------------
// The package, in memory only (the paths do not exist on disk):
//   /scc-fuzz/P/source/P/statecharts/G/   the group file and its state files
//   /scc-fuzz/P/data/P/                   StatechartProfiles-P.xml
const fs::path kGroupDir = "/scc-fuzz/P/source/P/statecharts/G";
const fs::path kDataDir = "/scc-fuzz/P/data/P";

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

void checkDefaults(const std::vector<scc::model::Parameter>& params) {
  for (const scc::model::Parameter& p : params) {
    scc::model::Type type = p.parsedType();
    for (const scc::model::DefaultValue& d : p.defaults) {
      if (type.valid()) scc::fuzz::checkValue(d.value, type);
    }
  }
}

// The model's properties: defaults decode and encode back, conditions are well-formed trees,
// and the writers take what the readers built.
void checkState(const scc::model::State& state) {
  checkDefaults(state.inputs);
  checkDefaults(state.outputs);
  checkDefaults(state.locals);
  for (const scc::model::Condition& c : state.conditions)
    scc::fuzz::checkCondition(c.expression);
  (void)state.raisableEvents();
  (void)scc::io::writeState(state);
}

// `fixed`: the state files that are the same for every input (Child.xml), not checked again.
void checkModels(const scc::resolve::Workspace& ws, const std::set<std::string>& fixed) {
  for (const auto& group : ws.groups()) {
    (void)scc::io::writeGroup(*group);
    for (const scc::model::StateEntry& e : group->states) {
      if (e.state && !fixed.contains(e.filename)) checkState(*e.state);
    }
  }
  (void)scc::io::writeProfiles(ws.profiles());
  for (const std::string& p : ws.profiles().names())
    (void)ws.profiles().lineage(p);
}

// scc format: what it writes is canonical, and it reads back without errors.
void checkCanonical(std::string_view text, const std::string& name) {
  scc::SourceManager sources;
  scc::DiagnosticEngine diags(sources);
  scc::FileId file = sources.addFile(name, std::string(text));
  auto canonical = scc::io::canonicalText(file, sources, diags);
  scc::fuzz::checkLocations(diags);
  if (!canonical) return;
  scc::SourceManager sources2;
  scc::DiagnosticEngine diags2(sources2);
  scc::FileId again = sources2.addFile(name, *canonical);
  auto twice = scc::io::canonicalText(again, sources2, diags2);
  if (!twice) {
    std::ostringstream why;
    scc::printText(why, diags2, scc::TextOptions{});
    violated("scc format wrote a file it cannot read back", *canonical + "\n" + why.str());
  }
  if (*twice != *canonical)
    violated("scc format is not idempotent", *canonical + "\n----\n" + *twice);
}

// A state file read on its own, for the package built around it.
std::shared_ptr<scc::model::State> readStateAlone(std::string_view text) {
  scc::SourceManager sources;
  scc::DiagnosticEngine diags(sources);
  scc::FileId file = sources.addFile("Fuzzed.xml", std::string(text));
  std::shared_ptr<scc::model::State> state = scc::io::readState(file, sources, diags);
  scc::fuzz::checkLocations(diags);
  return state;
}

struct Section {
  std::string name;
  std::string_view contents;
};

// A file of the package; `fromInput` if its contents are (part of) the input, not one of the
// fixed or fitted files around it.
struct PackageFile {
  fs::path path;
  std::string contents;
  bool fromInput = false;
};

// The files as a package; `variant` picks the options, as scc validate --profile and scc
// generate would use them, and the diagnostic formats printed (JSON on one input in 16, SARIF on
// one in 256: printing and parsing them back costs more than the rest of an input, and their
// printers meet every kind of diagnostic all the same).
void validatePackage(const std::vector<PackageFile>& files, unsigned variant) {
  scc::SourceManager sources;
  scc::DiagnosticEngine diags(sources);
  scc::resolve::Workspace ws(sources, diags);
  // One thread: the fuzzer runs on one core, and a run must not depend on scheduling.
  ws.setLoadThreads(1);
  for (const PackageFile& f : files)
    ws.addMemoryFile(f.path, f.contents);
  ws.load();
  std::vector<const scc::model::Group*> groups;
  for (const auto& g : ws.groups())
    groups.push_back(g.get());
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
  std::set<std::string> fixed;
  for (const PackageFile& f : files) {
    if (!f.fromInput && f.contents == kChild) fixed.insert(f.path.filename().string());
  }
  checkModels(ws, fixed);
  scc::fuzz::checkLocations(diags);
  scc::fuzz::printAll(diags, (variant & 0x78U) == 0x78U, (variant & 0x7F8U) == 0xF8U);
  // Writing a file canonically reads it twice more: on a quarter of the inputs, and only the
  // files that come from the input (the fixed ones are the same every time).
  if ((variant & 0x60U) == 0) {
    for (const PackageFile& f : files) {
      if (f.fromInput) checkCanonical(f.contents, f.path.filename().string());
    }
  }
  // SCC_FUZZ_PRINT=1 shows what scc validate would print, to see what an input reaches.
  static const bool show = std::getenv("SCC_FUZZ_PRINT") != nullptr;
  if (show) scc::printText(std::cerr, diags, scc::TextOptions{});
}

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

// The options of an input: from its last byte and its size. Not from the last byte alone: most
// inputs end in a line break, and would all be validated with the same options.
// Bits 0-7: the last byte mixed with the size; bits 8-10: the size modulo 8.
unsigned optionsOf(std::string_view data) {
  if (data.empty()) return 0;
  auto size = static_cast<unsigned>(data.size());
  return ((static_cast<unsigned char>(data.back()) ^ (size * 37U)) & 0xFFU) | ((size & 7U) << 8);
}

// libxml2 keeps what it last parsed until the next parse: the per-thread parser context that
// scc reuses (scc/io/internal/Xml.cpp) holds the input buffers, the version and encoding
// strings and the error of the last document, and a global holds the last error. An input
// would leave a different number of them behind than the one before it, which libFuzzer takes
// for a leak and runs the input a second time (and then scans the heap). A fixed file parsed
// last leaves the same behind after every input.
void settleLibxml() {
  scc::SourceManager sources;
  scc::DiagnosticEngine diags(sources);
  scc::model::ProfileTree tree;
  (void)scc::io::readProfiles(sources.addFile("settle.xml", "<Profiles/>\n"), sources, diags, tree);
  xmlResetLastError();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* bytes, std::size_t size) {
  std::string_view data(reinterpret_cast<const char*>(bytes), size);
  char mode = 'S';
  if (!data.empty() && (data[0] == 'S' || data[0] == 'G' || data[0] == 'P' || data[0] == 'B')) {
    mode = data[0];
    data.remove_prefix(1);
  }
  std::vector<PackageFile> files;
  auto add = [&](const fs::path& dir, const std::string& name, std::string_view contents,
                 bool fromInput = false) {
    files.push_back({dir / name, std::string(contents), fromInput});
  };
  switch (mode) {
    case 'S': {
      auto state = readStateAlone(data);
      // Named after the state, when it can be, so that the group's naming rule passes and the
      // other rules are reached.
      std::string file =
          state && safeFileName(state->name + ".xml") ? state->name + ".xml" : "Fuzzed.xml";
      if (file == "Child.xml" || file == "Parent.xml") file = "Fuzzed.xml";
      add(kGroupDir, file, data, true);
      add(kGroupDir, "Child.xml", kChild);
      add(kGroupDir, "Parent.xml", parentFile(state.get()));
      add(kGroupDir, "G.scgxml", groupFile({file, "Child.xml", "Parent.xml"}));
      add(kDataDir, "StatechartProfiles-P.xml", kProfiles);
      break;
    }
    case 'G':
      add(kGroupDir, "G.scgxml", data, true);
      add(kGroupDir, "Child.xml", kChild);
      add(kGroupDir, "Parent.xml", parentFile(nullptr));
      add(kDataDir, "StatechartProfiles-P.xml", kProfiles);
      break;
    case 'P':
      add(kDataDir, "StatechartProfiles-P.xml", data, true);
      add(kGroupDir, "Child.xml", kChild);
      add(kGroupDir, "Parent.xml", parentFile(nullptr));
      add(kGroupDir, "G.scgxml", groupFile({"Child.xml", "Parent.xml"}));
      break;
    default: {
      std::vector<std::string> states;
      bool hasGroup = false;
      for (const Section& s : splitBundle(data)) {
        bool profiles = s.name.rfind("StatechartProfiles-", 0) == 0;
        bool group = s.name.ends_with(".scgxml");
        hasGroup = hasGroup || group;
        if (!profiles && !group) states.push_back(s.name);
        add(profiles ? kDataDir : kGroupDir, s.name, s.contents, true);
      }
      // State files alone still meet the group rules.
      if (!hasGroup) add(kGroupDir, "G.scgxml", groupFile(states));
      break;
    }
  }
  validatePackage(files, optionsOf(data));
  settleLibxml();
  return 0;
}
