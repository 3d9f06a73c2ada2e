// Parameter mappings of all five sourceTypes, and their order: the ToParents lists are applied
// after leaving the source and before entering the target.
#include "RuntimeHarness.h"
#include "scc/runtime/UserState.h"

namespace scc {
namespace {

using runtime::Value;

class Producer : public runtime::UserState {
 public:
  void onEnter() override {
    setOutput("out", getInput<int>("in") + getInput<int>("offset"));
    sendEvent("Produced", {{"carried", Value(std::int32_t{42})}});
  }
};

class Consumer : public runtime::UserState {
 public:
  void onEnter() override {
    for (const char* n : {"a", "b", "c", "d", "e"})
      setOutput(std::string("r") + n, getInput(n));
    if (isInputParameterSet("fromDatafield")) setOutput("rDatafield", getInput("fromDatafield"));
    sendEvent("Done");
  }
};

class FixedDatafield : public runtime::DatafieldSource {
 public:
  std::optional<Value> read(std::string_view name) const override {
    if (name == "Robot.joints.Elbow") return Value(1.5F);
    return std::nullopt;
  }
};

class Mapping : public ::testing::Test {
 protected:
  Mapping() {
    h.registry.add<Producer>("MappingGroup", "Producer");
    h.registry.add<Consumer>("MappingGroup", "Consumer");
  }
  test::RuntimeHarness h{{test::runtimeData("RuntimeTests")}};
};

int intOutput(const runtime::RunResult& r, const std::string& name) {
  const Value* v = test::output(r, name);
  if (v == nullptr || v->get<std::int32_t>() == nullptr) {
    ADD_FAILURE() << "no int output " << name;
    return -1;
  }
  return *v->get<std::int32_t>();
}

TEST_F(Mapping, EverySourceTypeReachesItsTarget) {
  auto chartOwner = std::make_unique<runtime::Statechart>(h.program("MappingGroup", "MappingTop"));
  runtime::Statechart& chart = *chartOwner;
  FixedDatafield datafields;
  chart.setDatafieldSource(&datafields);
  chart.start({});
  runtime::RunResult r = chart.wait(std::chrono::seconds(10));
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.endState, "Success");
  EXPECT_EQ(intOutput(r, "fromOutput"), 12);      // Output: 7 (default of inValue) + 5 (Value)
  EXPECT_EQ(intOutput(r, "fromEvent"), 42);       // Event: the parameter the event carried
  EXPECT_EQ(intOutput(r, "fromParentInput"), 7);  // Parent input
  EXPECT_EQ(intOutput(r, "fromValue"), 3);        // Value
  EXPECT_EQ(intOutput(r, "fromLocal"),
            12);  // Parent local, set by ToParentsLocal of the same transition
  EXPECT_EQ(intOutput(r, "localAtExit"), 12);      // Parent source in a ToParentsOutput list
  const Value* df = test::output(r, "datafield");  // DataField, read when the transition fired
  ASSERT_NE(df, nullptr);
  EXPECT_EQ(*df->get<float>(), 1.5F);
}

TEST_F(Mapping, InputsGivenToTheTopStateReplaceDefaults) {
  auto chartOwner = std::make_unique<runtime::Statechart>(h.program("MappingGroup", "MappingTop"));
  runtime::Statechart& chart = *chartOwner;
  FixedDatafield datafields;
  chart.setDatafieldSource(&datafields);
  chart.start({{"inValue", Value(std::int32_t{100})}});
  runtime::RunResult r = chart.wait(std::chrono::seconds(10));
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(intOutput(r, "fromParentInput"), 100);
  EXPECT_EQ(intOutput(r, "fromOutput"), 105);
}

TEST_F(Mapping, AMissingDatafieldFailsTheTransitionTarget) {
  runtime::RunResult r = h.run("MappingGroup", "MappingTop");
  EXPECT_EQ(r.outcome, runtime::RunResult::Outcome::Failed);
  EXPECT_NE(r.reason.find("datafield 'Robot.joints.Elbow' is not available"), std::string::npos)
      << r.reason;
}

}  // namespace
}  // namespace scc
