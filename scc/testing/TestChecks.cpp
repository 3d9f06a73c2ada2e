#include "scc/testing/TestChecks.h"

#include <algorithm>
#include <array>
#include <nlohmann/json.hpp>

#include "scc/json/ValueCodec.h"
#include "scc/support/Text.h"
#include "scc/testing/ChartStates.h"

namespace scc::testing {
namespace {

std::vector<std::string> names(const std::vector<model::Parameter>& params) {
  std::vector<std::string> out;
  for (const model::Parameter& p : params)
    out.push_back(p.name);
  return out;
}

class Checker {
 public:
  Checker(const StateUnderTest& under, DiagnosticEngine& diags)
      : state_(under.state), diags_(diags), sources_(diags.sources()) {}

  bool ok() const { return ok_; }

  // An input or output: it exists, and the value is one of its type. The value in the plain
  // encoding, or nullopt.
  std::optional<std::string> parameter(model::ParameterKind kind, const std::string& name,
                                       const std::string& value, SourceLoc loc) {
    const char* what = kind == model::ParameterKind::Input ? "input" : "output";
    const model::Parameter* p = state_.findParameter(kind, name);
    if (p == nullptr) {
      auto all = names(state_.parameters(kind));
      auto& d = report(
          Rule::TestParameterUnknown, sources_.attributeLoc(loc, "name"),
          "state '" + state_.name + "' has no " + what + " '" + name + "'" + didYouMean(name, all));
      d.note(all.empty() ? "it has no " + std::string(what) + "s"
                         : "its " + std::string(what) + "s are " + quotedList(all));
      return std::nullopt;
    }
    model::Type type = p->parsedType();
    if (!type.valid()) return value;  // scc run's validation names the unknown type
    auto parsed = json::parseAnyValue(value, type);
    if (!parsed) {
      report(Rule::TestValueInvalid, sources_.attributeLoc(loc, "value"),
             std::string(what) + " '" + name + "': not a valid " + type.docName() + ": " +
                 parsed.error().message);
      return std::nullopt;
    }
    return json::encodePlainValue(*parsed);
  }

  // ExpectEndState: an end state of the state's substates, or, for a state without substates
  // (and for a Failure that came up), the event it raises (scc-run(1), RESULT).
  void endState(const model::TestNamed& e) {
    std::vector<std::string> ends;
    for (const model::Substate& s : state_.substates) {
      if (s.isEnd()) ends.push_back(s.name);
    }
    std::vector<std::string> allowed = ends;
    if (state_.substates.empty()) allowed = state_.raisableEvents();
    if (std::find(allowed.begin(), allowed.end(), model::kFailureEvent) == allowed.end())
      allowed.push_back(std::string(model::kFailureEvent));
    if (std::find(allowed.begin(), allowed.end(), e.name) != allowed.end()) return;
    auto& d = report(Rule::TestEndUnknown, sources_.attributeLoc(e.loc, "name"),
                     "state '" + state_.name + "' has no end state '" + e.name + "'" +
                         didYouMean(e.name, allowed));
    if (state_.substates.empty()) {
      d.note("it has no substates: its end state is the event it raises, " +
             quotedList(allowed, "or"));
    } else {
      d.note(ends.empty() ? "it has no EndState substates"
                          : "its end states are " + quotedList(ends));
    }
  }

  void event(const model::TestNamed& e) {
    std::vector<std::string> events = state_.raisableEvents();
    if (std::find(events.begin(), events.end(), e.name) != events.end()) return;
    report(
        Rule::TestEndUnknown, sources_.attributeLoc(e.loc, "name"),
        "state '" + state_.name + "' raises no event '" + e.name + "'" + didYouMean(e.name, events))
        .note("the events it can raise are " + quotedList(events));
  }

  // ExpectObject and ExpectJoint need a simulated robot; a position is a Vector3.
  bool simulated(SourceLoc loc, const char* tag, bool hasSim) {
    if (hasSim) return true;
    report(Rule::TestSimExpectation, loc,
           std::string("<") + tag + "> needs a simulated robot, and the test has none")
        .note(
            "give the test a scene=\"FILE.scene.json\", robot=\"FILE.urdf\" or "
            "scenario=\"FILE.scx\"");
    return false;
  }

  std::optional<std::array<double, 3>> position(const model::TestObject& o) {
    auto parsed = json::parseAnyValue(o.position, model::Type::parse("::armarx::Vector3Base"));
    if (!parsed) {
      report(Rule::TestValueInvalid, sources_.attributeLoc(o.loc, "position"),
             "object '" + o.name +
                 "': not a position (a Vector3 in mm, {\"x\":1,\"y\":2,\"z\":3}): " +
                 parsed.error().message);
      return std::nullopt;
    }
    nlohmann::json j = nlohmann::json::parse(json::encodePlainValue(*parsed));
    return std::array<double, 3>{j["x"].get<double>(), j["y"].get<double>(), j["z"].get<double>()};
  }

  void visits(const model::TestVisits& v, const std::vector<ChartState>& states) {
    SourceLoc at = sources_.attributeLoc(v.loc, "state");
    const std::string top = state_.name;
    bool isPath = v.state.find('/') != std::string::npos;
    std::string path = !isPath || startsWith(v.state, top + "/") ? v.state : top + "/" + v.state;
    std::vector<const ChartState*> matches;
    for (const ChartState& s : states) {
      std::string_view last = std::string_view(s.path).substr(s.path.rfind('/') + 1);
      if (isPath ? s.path == path : last == v.state) matches.push_back(&s);
      // Below a DynamicRemoteState anything may run.
      if (s.dynamic && isPath && startsWith(path, s.path + "/")) return;
    }
    if (matches.empty()) {
      if (!isPath && std::any_of(states.begin(), states.end(),
                                 [](const ChartState& s) { return s.dynamic; })) {
        return;
      }
      std::vector<std::string> paths;
      for (const ChartState& s : states) {
        if (!s.end && s.path.find('/') != std::string::npos) paths.push_back(s.path);
      }
      auto& d = report(Rule::TestVisitsUnknown, at,
                       "no state '" + v.state + "' in the chart of '" + top + "'" +
                           didYouMean(isPath ? path : v.state, paths));
      d.note(paths.empty() ? "'" + top + "' has no substates"
                           : "its states are " + quotedList(paths));
      return;
    }
    bool entered = std::any_of(matches.begin(), matches.end(),
                               [](const ChartState* s) { return !s->end && s->traced; });
    if (entered) return;
    const ChartState& s = *matches.front();
    if (s.end) {
      auto& d =
          report(Rule::TestVisitsUnknown, at,
                 "'" + s.path + "' is an end state: it is never entered, its parent ends there");
      // An end state of the state under test itself is what ExpectEndState checks.
      if (s.path.find('/') == s.path.rfind('/'))
        d.note("use <ExpectEndState name=\"" + s.path.substr(s.path.rfind('/') + 1) +
               "\"/> for the end state of the state under test");
      return;
    }
    report(Rule::TestVisitsUnknown, at,
           "'" + s.path + "' runs in the offerer of group '" + s.offererGroup +
               "', whose states are not in the trace of scc run")
        .note("add singleProcess=\"yes\" to the test to run every group in one process");
  }

 private:
  Diagnostic& report(Rule rule, SourceLoc loc, std::string message) {
    ok_ = false;
    return diags_.report(rule, loc, std::move(message));
  }

  const model::State& state_;
  DiagnosticEngine& diags_;
  const SourceManager& sources_;
  bool ok_ = true;
};

}  // namespace

bool checkTest(const model::StatechartTest& test, const StateUnderTest& under,
               DiagnosticEngine& diags, Expectations& out) {
  Checker check(under, diags);
  for (const model::TestInput& in : test.inputs)
    check.parameter(model::ParameterKind::Input, in.name, in.value, in.loc);
  for (const model::TestOutput& o : test.outputs) {
    if (auto value = check.parameter(model::ParameterKind::Output, o.name, o.value, o.loc))
      out.outputs.push_back({o.name, *value, o.value, o.tolerance});
  }
  if (test.endState) {
    check.endState(*test.endState);
    out.endState = test.endState->name;
  }
  if (test.event) {
    check.event(*test.event);
    out.event = test.event->name;
  }
  if (test.outcome) out.outcome = test.outcome->name;
  for (const model::TestObject& o : test.objects) {
    if (!check.simulated(o.loc, "ExpectObject", under.simulated)) continue;
    if (auto p = check.position(o))
      out.objects.push_back({o.name, (*p)[0], (*p)[1], (*p)[2], o.tolerance});
  }
  for (const model::TestJoint& j : test.joints) {
    if (check.simulated(j.loc, "ExpectJoint", under.simulated))
      out.joints.push_back({j.name, j.value, j.tolerance});
  }
  if (!test.visits.empty()) {
    std::vector<ChartState> states =
        chartStates(under.ws, under.group, under.state, under.inProcess);
    for (const model::TestVisits& v : test.visits) {
      check.visits(v, states);
      out.visits.push_back({v.state, v.count});
    }
  }
  return check.ok();
}

}  // namespace scc::testing
