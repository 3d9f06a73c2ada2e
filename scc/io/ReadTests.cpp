// Builds a model::StatechartTestFile from a <StatechartTests> document (schemas/test.xsd).
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "scc/io/XmlReader.h"
#include "scc/io/internal/Read.h"
#include "scc/io/internal/Schemas.h"
#include "scc/io/internal/Xml.h"

namespace scc::io {
namespace {

using namespace detail;

// The schema has checked the number's form and range.
long wholeNumber(const std::string& text) {
  long n = 0;
  std::from_chars(text.data(), text.data() + text.size(), n);
  return n;
}

class TestBuilder {
 public:
  TestBuilder(FileId file, const SourceManager& sources, DiagnosticEngine& diags)
      : cursor_(file, sources), diags_(diags) {}

  model::StatechartTestFile build(const xmlNode* root, FileId file) {
    model::StatechartTestFile out;
    out.file = file;
    cursor_.locate(root);
    for (const xmlNode* c = firstElement(root); c != nullptr; c = nextElement(c)) {
      SourceLoc loc = cursor_.locate(c);
      if (isElement(c, "PackagePath")) {
        out.packagePath.push_back({attributeOr(c, "dir"), loc});
      } else if (isElement(c, "StatechartTest")) {
        out.tests.push_back(readTest(c, loc));
      }
    }
    return out;
  }

 private:
  model::StatechartTest readTest(const xmlNode* e, SourceLoc loc) {
    model::StatechartTest t;
    t.loc = loc;
    t.name = attributeOr(e, "name");
    t.group = attributeOr(e, "group");
    t.state = attributeOr(e, "state");
    if (auto ms = attribute(e, "timeoutMs")) t.timeoutMs = wholeNumber(*ms);
    t.profile = attribute(e, "profile");
    t.scene = attribute(e, "scene");
    t.robot = attribute(e, "robot");
    t.scenario = attribute(e, "scenario");
    t.simSpeed = attribute(e, "simSpeed");
    t.singleProcess = attributeOr(e, "singleProcess") == "yes";
    t.skip = attribute(e, "skip");
    for (const xmlNode* c = firstElement(e); c != nullptr; c = nextElement(c)) {
      SourceLoc at = cursor_.locate(c);
      std::string_view tag = name(c);
      if (tag == "Input") {
        model::TestInput in{attributeOr(c, "name"), attributeOr(c, "value"), at};
        if (const auto* first = findByName(t.inputs, in.name))
          duplicate(at, "input '" + in.name + "' is given twice", first->loc);
        t.inputs.push_back(std::move(in));
      } else if (tag == "ExpectOutput") {
        model::TestOutput o{attributeOr(c, "name"), attributeOr(c, "value"), tolerance(c), at};
        if (const auto* first = findByName(t.outputs, o.name))
          duplicate(at, "output '" + o.name + "' is expected twice", first->loc);
        t.outputs.push_back(std::move(o));
      } else if (tag == "ExpectObject") {
        model::TestObject o{attributeOr(c, "name"), attributeOr(c, "position"), tolerance(c), at};
        if (const auto* first = findByName(t.objects, o.name))
          duplicate(at, "object '" + o.name + "' is expected twice", first->loc);
        t.objects.push_back(std::move(o));
      } else if (tag == "ExpectJoint") {
        model::TestJoint j{attributeOr(c, "name"),
                           std::strtod(attributeOr(c, "value").c_str(), nullptr), tolerance(c), at};
        if (const auto* first = findByName(t.joints, j.name))
          duplicate(at, "joint '" + j.name + "' is expected twice", first->loc);
        t.joints.push_back(std::move(j));
      } else if (tag == "ExpectVisits") {
        model::TestVisits v{attributeOr(c, "state"), wholeNumber(attributeOr(c, "count")), at};
        for (const auto& first : t.visits) {
          if (first.state == v.state)
            duplicate(at, "the visits of '" + v.state + "' are expected twice", first.loc);
        }
        t.visits.push_back(std::move(v));
      } else if (tag == "ExpectEndState") {
        setOnce(t.endState, {attributeOr(c, "name"), at}, "ExpectEndState");
      } else if (tag == "ExpectEvent") {
        setOnce(t.event, {attributeOr(c, "name"), at}, "ExpectEvent");
      } else if (tag == "ExpectOutcome") {
        setOnce(t.outcome, {attributeOr(c, "value"), at}, "ExpectOutcome");
      }
    }
    return t;
  }

  // The schema has checked that it is a number from 0 up.
  static double tolerance(const xmlNode* e) {
    auto text = attribute(e, "tolerance");
    double t = text ? std::strtod(text->c_str(), nullptr) : 0;
    return std::isfinite(t) && t >= 0 ? t : 0;
  }

  template <typename T>
  static const T* findByName(const std::vector<T>& items, const std::string& name) {
    for (const T& item : items) {
      if (item.name == name) return &item;
    }
    return nullptr;
  }

  // A test has one end state, one event and one outcome: a second one would contradict or
  // repeat the first.
  void setOnce(std::optional<model::TestNamed>& slot, model::TestNamed value, const char* tag) {
    if (slot) {
      duplicate(value.loc, std::string("a test has one <") + tag + ">; this is the second",
                slot->loc);
      return;
    }
    slot = std::move(value);
  }

  void duplicate(SourceLoc at, std::string message, SourceLoc first) {
    diags_.report(Rule::TestDuplicate, at, std::move(message)).note(first, "the first is here");
  }

  LocationCursor cursor_;
  DiagnosticEngine& diags_;
};

}  // namespace

std::optional<model::StatechartTestFile> readTests(FileId file, const SourceManager& sources,
                                                   DiagnosticEngine& diags) {
  DocPtr doc = parseXml(file, sources, diags);
  if (!doc) return std::nullopt;
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  if (!expectRoot(root, "StatechartTests", file, sources, diags)) return std::nullopt;
  if (!validateSchema(doc.get(), SchemaKind::Tests, file, sources, diags)) return std::nullopt;
  return TestBuilder(file, sources, diags).build(root, file);
}

}  // namespace scc::io
