// The writer: special characters survive read -> write -> read, and a model built in code is
// written in the editor's style (tabs, attribute order, empty lists as <X/>, parameters and
// substates sorted by name, a blank line at the end).
#include <gtest/gtest.h>

#include "TestSupport.h"
#include "scc/io/XmlReader.h"
#include "scc/io/XmlWriter.h"

namespace scc {
namespace {

constexpr const char* kUuid = "0123ABCD-0000-4000-8000-0000000000AA";
constexpr const char* kOtherUuid = "0123ABCD-0000-4000-8000-0000000000BB";

std::shared_ptr<model::State> read(test::Harness& h, const std::string& text,
                                   const char* path = "G/S.xml") {
  auto state = io::readState(h.add(path, text), h.sources, h.diags);
  EXPECT_TRUE(state) << ::testing::PrintToString(h.list()) << "\n" << text;
  EXPECT_TRUE(h.list().empty()) << ::testing::PrintToString(h.list()) << "\n" << text;
  return state;
}

model::Parameter param(std::string name, std::string type, std::string docType) {
  model::Parameter p;
  p.name = std::move(name);
  p.type = std::move(type);
  p.docType = std::move(docType);
  return p;
}

// Every character XML treats specially, and line breaks and tabs.
const std::string kNasty = "a&b <c> \"d\" 'e' &amp; ]]> \n\ttab\r\nend";
// The same for names: no line breaks (a name is one line), but everything else.
const std::string kNastyName = "a&b <c> \"d\" 'e' &amp; ]]> x";

model::State nastyState() {
  model::State s;
  s.name = "S";
  s.uuid = kUuid;
  model::Parameter p = param(kNastyName, "::armarx::StringVariantData", "string");
  p.description = kNasty;
  p.defaults.push_back(
      {std::string("Pro'file\"&"),
       R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::StringVariantData","value":"it's \"quoted\" <&>"}})",
       kNasty,
       {}});
  s.inputs.push_back(p);
  model::Substate sub;
  sub.name = kNastyName;
  sub.refuuid = kOtherUuid;
  s.substates.push_back(sub);
  model::Substate end;
  end.kind = model::SubstateKind::End;
  end.name = "Success";
  end.event = "Success";
  s.substates.push_back(end);
  s.events.push_back({"Success", kNasty, {}});
  s.startState = model::StartState{kNastyName, {}, {}, {}};
  model::Transition t;
  t.from = kNastyName;
  t.to = "Success";
  t.eventName = "Success";
  model::ParameterMapping m;
  m.sourceTypeText = "Value";
  m.to = "x";
  m.value = R"({"a":"<'\">&"})";
  t.mappings.push_back(m);
  s.transitions.push_back(t);
  s.conditions.push_back(
      {"Success", "O.\"c h\".d equals(\"a&b\") && !O.c.e larger(1) || O.c.f smaller(2)", {}});
  return s;
}

TEST(Writer, SpecialCharactersRoundTripThroughReadWriteRead) {
  const model::State original = nastyState();
  std::string written = io::writeState(original);
  test::Harness h;
  auto back = read(h, written);
  ASSERT_TRUE(back);
  ASSERT_EQ(back->inputs.size(), 1U);
  const model::Parameter& p = back->inputs[0];
  EXPECT_EQ(p.name, kNastyName);
  // Text content keeps its line breaks and tabs; a CR is written as &#13; so it is kept too.
  EXPECT_EQ(p.description, kNasty);
  ASSERT_EQ(p.defaults.size(), 1U);
  EXPECT_EQ(p.defaults[0].profile, "Pro'file\"&");
  EXPECT_EQ(p.defaults[0].value, original.inputs[0].defaults[0].value);
  // Attributes keep their line breaks and tabs (a raw one would be read back as a space).
  EXPECT_EQ(p.defaults[0].docValue, kNasty);
  ASSERT_NE(back->findSubstate(kNastyName), nullptr);
  EXPECT_EQ(back->findSubstate(kNastyName)->refuuid, kOtherUuid);
  EXPECT_EQ(back->events.at(0).description, kNasty);
  ASSERT_TRUE(back->startState);
  EXPECT_EQ(back->startState->substateName, kNastyName);
  EXPECT_EQ(back->transitions.at(0).from, kNastyName);
  EXPECT_EQ(back->transitions.at(0).mappings.at(0).value,
            original.transitions[0].mappings[0].value);
  EXPECT_EQ(back->conditions.at(0).expression, original.conditions[0].expression);
  // And writing what was read gives the same bytes again.
  EXPECT_EQ(io::writeState(*back), written);
}

TEST(Writer, HowSpecialCharactersAreWritten) {
  model::State s;
  s.name = "S";
  s.uuid = kUuid;
  model::Parameter p = param("p", "::armarx::StringVariantData", "string");
  p.description = "1 < 2 & \"3\" > 'x'\n\tnext";
  p.defaults.push_back({std::nullopt, R"({"v":"it's"})", "a\"b'c\nd\te&f<g>", {}});
  s.inputs.push_back(p);
  std::string written = io::writeState(s);
  // Text: only & < > need escaping; quotes, tabs and line breaks are written as they are.
  EXPECT_NE(written.find("<Description>1 &lt; 2 &amp; \"3\" &gt; 'x'\n\tnext</Description>"),
            std::string::npos)
      << written;
  // value='...' uses single quotes (as the editor does for JSON), so ' is escaped and " is not.
  EXPECT_NE(written.find(R"(value='{"v":"it&apos;s"}')"), std::string::npos) << written;
  // docValue="..." escapes " but not '; line breaks and tabs become character references.
  EXPECT_NE(written.find(R"(docValue="a&quot;b'c&#10;d&#9;e&amp;f&lt;g&gt;")"), std::string::npos)
      << written;
}

TEST(Writer, AttributesOfAFileTheEditorWroteSurviveWithTheirEscapes) {
  // As in the samples: docValue holds backslash-n text, value holds JSON in single quotes.
  const std::string text =
      "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
      "<State version=\"1.2\" name=\"S\" uuid=\"0123ABCD-0000-4000-8000-0000000000AA\" "
      "width=\"800\" height=\"600\" "
      "type=\"Normal State\">\n"
      "\t<InputParameters>\n"
      "\t\t<Parameter name=\"p\" type=\"::armarx::StringVariantData\" docType=\"string\" "
      "optional=\"no\">\n"
      "\t\t\t<DefaultValue "
      "value='{\"type\":\"::armarx::SingleVariantBase\",\"variant\":{\"typeName\":"
      "\"::armarx::StringVariantData\",\"value\":\"a &amp; b &lt;c&gt; &apos;q&apos;\"}}' "
      "docValue=\"2930\\n5610 "
      "&quot;x&quot;&#10;y\"/>\n"
      "\t\t</Parameter>\n"
      "\t</InputParameters>\n"
      "\t<OutputParameters/>\n"
      "\t<LocalParameters/>\n"
      "\t<Substates/>\n"
      "\t<Events/>\n"
      "\t<Transitions/>\n"
      "</State>\n"
      "\n";
  test::Harness h;
  auto state = read(h, text);
  ASSERT_TRUE(state);
  const model::DefaultValue& d = state->inputs.at(0).defaults.at(0);
  EXPECT_NE(d.value.find("\"value\":\"a & b <c> 'q'\""), std::string::npos) << d.value;
  EXPECT_EQ(d.docValue, "2930\\n5610 \"x\"\ny");
  EXPECT_EQ(io::writeState(*state), text);
}

// ---------------------------------------------------------------------------------------------
// A model built in code, in the editor's style.

model::State builtInCode() {
  model::State s;
  s.name = "Main";
  s.uuid = kUuid;
  // Deliberately out of order: the editor sorts parameters and substates by name (byte order,
  // so upper case first, as in the samples).
  model::Parameter speed = param("speed", "::armarx::FloatVariantData", "float");
  speed.defaults.push_back(
      {std::string("TEOSimulation"),
       R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::FloatVariantData","value":0.5}})",
       std::string("0.5"),
       {}});
  s.inputs.push_back(speed);
  model::Parameter map = param(
      "JointTargets", "::armarx::StringValueMapBase(::armarx::FloatVariantData)", "Map(float)");
  map.description = "Target per joint";
  s.inputs.push_back(map);
  model::Parameter counter = param("counter", "::armarx::IntVariantData", "int");
  counter.optionalText = "yes";
  s.locals.push_back(counter);

  model::Substate success;
  success.kind = model::SubstateKind::End;
  success.name = "Success";
  success.event = "Success";
  success.layout = {"600", "40", "100"};
  model::Substate move;
  move.name = "Move";
  move.refuuid = kOtherUuid;
  move.layout = {"30", "40.5", "100.002"};
  model::Substate wait;
  wait.kind = model::SubstateKind::Remote;
  wait.name = "Wait";
  wait.refuuid = "5CC0A17E-0000-4000-8000-000000000001";
  wait.proxyName = "SccUtilityRemoteStateOfferer";
  model::Substate dynamic;
  dynamic.kind = model::SubstateKind::DynamicRemote;
  dynamic.name = "Anything";
  s.substates = {success, wait, move, dynamic};

  // Events keep their order (the editor does not sort them).
  s.events.push_back({"Success", std::nullopt, {}});
  s.events.push_back({"Failure", std::string("Event for statechart-internal failures"), {}});

  model::StartState start;
  start.substateName = "Move";
  model::ParameterMapping fromParent;
  fromParent.sourceTypeText = "Parent";
  fromParent.from = "speed";
  fromParent.to = "speed";
  start.mappings.push_back(fromParent);
  s.startState = start;

  model::Transition done;
  done.from = "Move";
  done.to = "Wait";
  done.eventName = "Done";
  model::ParameterMapping value;
  value.sourceTypeText = "Value";
  value.to = "durationMs";
  value.value =
      R"({"type":"::armarx::SingleVariantBase","variant":{"typeName":"::armarx::IntVariantData","value":100}})";
  done.mappings.push_back(value);
  model::ParameterMapping out;
  out.sourceTypeText = "Output";
  out.from = "count";
  out.to = "counter";
  done.toParentsLocal.push_back(out);
  done.supportPoints.present = true;
  done.supportPoints.points.push_back({"10", "20.5", {}});
  model::Transition detached;
  detached.from = "Wait";
  detached.eventName = "Success";
  s.transitions = {done, detached};
  return s;
}

constexpr const char* kBuiltInCode =
    "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
    "<State version=\"1.2\" name=\"Main\" uuid=\"0123ABCD-0000-4000-8000-0000000000AA\" "
    "width=\"800\" height=\"600\" type=\"Normal State\">\n"
    "\t<InputParameters>\n"
    "\t\t<Parameter name=\"JointTargets\" "
    "type=\"::armarx::StringValueMapBase(::armarx::FloatVariantData)\" docType=\"Map(float)\" "
    "optional=\"no\">\n"
    "\t\t\t<Description>Target per joint</Description>\n"
    "\t\t</Parameter>\n"
    "\t\t<Parameter name=\"speed\" type=\"::armarx::FloatVariantData\" docType=\"float\" "
    "optional=\"no\">\n"
    "\t\t\t<DefaultValue profile=\"TEOSimulation\" "
    "value='{\"type\":\"::armarx::SingleVariantBase\",\"variant\":{\"typeName\":\"::armarx::"
    "FloatVariantData\",\"value\":0.5}}' docValue=\"0.5\"/>\n"
    "\t\t</Parameter>\n"
    "\t</InputParameters>\n"
    "\t<OutputParameters/>\n"
    "\t<LocalParameters>\n"
    "\t\t<Parameter name=\"counter\" type=\"::armarx::IntVariantData\" docType=\"int\" "
    "optional=\"yes\"/>\n"
    "\t</LocalParameters>\n"
    "\t<Substates>\n"
    "\t\t<DynamicRemoteState name=\"Anything\"/>\n"
    "\t\t<LocalState name=\"Move\" refuuid=\"0123ABCD-0000-4000-8000-0000000000BB\" left=\"30\" "
    "top=\"40.5\" boundingSquareSize=\"100.002\"/>\n"
    "\t\t<EndState name=\"Success\" event=\"Success\" left=\"600\" top=\"40\" "
    "boundingSquareSize=\"100\"/>\n"
    "\t\t<RemoteState name=\"Wait\" refuuid=\"5CC0A17E-0000-4000-8000-000000000001\" "
    "proxyName=\"SccUtilityRemoteStateOfferer\"/>\n"
    "\t</Substates>\n"
    "\t<Events>\n"
    "\t\t<Event name=\"Success\"/>\n"
    "\t\t<Event name=\"Failure\">\n"
    "\t\t\t<Description>Event for statechart-internal failures</Description>\n"
    "\t\t</Event>\n"
    "\t</Events>\n"
    "\t<StartState substateName=\"Move\">\n"
    "\t\t<ParameterMappings>\n"
    "\t\t\t<ParameterMapping sourceType=\"Parent\" from=\"speed\" to=\"speed\"/>\n"
    "\t\t</ParameterMappings>\n"
    "\t</StartState>\n"
    "\t<Transitions>\n"
    "\t\t<Transition from=\"Move\" to=\"Wait\" eventName=\"Done\">\n"
    "\t\t\t<ParameterMappings>\n"
    "\t\t\t\t<ParameterMapping sourceType=\"Value\" from=\"\" to=\"durationMs\" "
    "value='{\"type\":\"::armarx::SingleVariantBase\",\"variant\":{\"typeName\":\"::armarx::"
    "IntVariantData\",\"value\":100}}'/>\n"
    "\t\t\t</ParameterMappings>\n"
    "\t\t\t<ParameterMappingsToParentsLocal>\n"
    "\t\t\t\t<ParameterMapping sourceType=\"Output\" from=\"count\" to=\"counter\"/>\n"
    "\t\t\t</ParameterMappingsToParentsLocal>\n"
    "\t\t\t<ParameterMappingsToParentsOutput/>\n"
    "\t\t\t<SupportPoints>\n"
    "\t\t\t\t<SupportPoint posX=\"10\" posY=\"20.5\"/>\n"
    "\t\t\t</SupportPoints>\n"
    "\t\t</Transition>\n"
    "\t\t<Transition from=\"Wait\" eventName=\"Success\">\n"
    "\t\t\t<ParameterMappings/>\n"
    "\t\t\t<ParameterMappingsToParentsLocal/>\n"
    "\t\t\t<ParameterMappingsToParentsOutput/>\n"
    "\t\t</Transition>\n"
    "\t</Transitions>\n"
    "</State>\n"
    "\n";

TEST(Writer, AModelBuiltInCodeIsWrittenInTheEditorsStyle) {
  EXPECT_EQ(io::writeState(builtInCode()), kBuiltInCode);
}

TEST(Writer, WhatItWritesReadsBackAndIsStable) {
  test::Harness h;
  auto back = read(h, kBuiltInCode);
  ASSERT_TRUE(back);
  EXPECT_EQ(io::writeState(*back), kBuiltInCode);
}

TEST(Writer, EmptyState) {
  model::State s;
  s.name = "Empty";
  s.uuid = kUuid;
  EXPECT_EQ(io::writeState(s),
            "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
            "<State version=\"1.2\" name=\"Empty\" uuid=\"0123ABCD-0000-4000-8000-0000000000AA\" "
            "width=\"800\" "
            "height=\"600\" type=\"Normal State\">\n"
            "\t<InputParameters/>\n"
            "\t<OutputParameters/>\n"
            "\t<LocalParameters/>\n"
            "\t<Substates/>\n"
            "\t<Events/>\n"
            "\t<Transitions/>\n"
            "</State>\n"
            "\n");
}

TEST(Writer, ExtElementsAreWrittenOnlyWhenPresent) {
  model::State s;
  s.name = "T";
  s.uuid = kUuid;
  s.conditions.push_back({"Touched", "O.c.d larger(5) && !O.c.e valid()", {}});
  s.timeout = model::Timeout{"TimedOut", "1500", {}};
  std::string written = io::writeState(s);
  EXPECT_NE(written.find("\t<Transitions/>\n"
                         "\t<Conditions>\n"
                         "\t\t<Condition event=\"Touched\" expression=\"O.c.d larger(5) &amp;&amp; "
                         "!O.c.e valid()\"/>\n"
                         "\t</Conditions>\n"
                         "\t<Timeout event=\"TimedOut\" ms=\"1500\"/>\n"
                         "</State>\n"),
            std::string::npos)
      << written;
  test::Harness h;
  auto back = read(h, written);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->timeout->ms, "1500");
  EXPECT_EQ(back->conditions.at(0).expression, "O.c.d larger(5) && !O.c.e valid()");
}

TEST(Writer, Group) {
  model::Group g;
  g.name = "Waving";
  g.package = "TEOWaving";
  g.generateContext = "true";
  g.proxies.push_back({"RobotAPIInterfaces.kinematicUnit", {}});
  g.configurationsPresent = true;
  g.configurations.push_back({"Root", "\nArmarX.X = a & <b>\n", {}});
  model::StateEntry main;
  main.filename = "MainState.xml";
  main.visibilityText = "public";
  model::StateEntry counter;
  counter.filename = "CounterState.xml";
  g.states = {main, counter};
  const std::string expected =
      "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
      "<StatechartGroup name=\"Waving\" package=\"TEOWaving\" generateContext=\"true\">\n"
      "\t<Proxies>\n"
      "\t\t<Proxy value=\"RobotAPIInterfaces.kinematicUnit\"/>\n"
      "\t</Proxies>\n"
      "\t<Configurations>\n"
      "\t\t<Configuration profileName=\"Root\">\nArmarX.X = a &amp; &lt;b&gt;\n</Configuration>\n"
      "\t</Configurations>\n"
      "\t<State filename=\"MainState.xml\" visibility=\"public\"/>\n"
      "\t<State filename=\"CounterState.xml\"/>\n"
      "</StatechartGroup>\n"
      "\n";
  EXPECT_EQ(io::writeGroup(g), expected);
  test::Harness h;
  auto back = io::readGroup(h.add("G/Waving.scgxml", expected), h.sources, h.diags);
  ASSERT_TRUE(back) << ::testing::PrintToString(h.list());
  EXPECT_EQ(back->configurations.at(0).text, "\nArmarX.X = a & <b>\n");
  EXPECT_EQ(io::writeGroup(*back), expected);
}

}  // namespace
}  // namespace scc
