// Parameters of a few MiB (a point cloud, a long trajectory) give the same result in one
// process and over Ice (until 2026-12-22, over 1 MiB, Ice's default message limit, the run
// failed with "offerer ... died" while the offerer was alive). Over the limit, the caller fails the
// state naming Ice.MessageSizeMax instead of sending what the other side would refuse.
#include <gmock/gmock.h>

#include "../runtime/RuntimeHarness.h"
#include "OfferersFixture.h"
#include "scc/runtime/UserState.h"

namespace scc {
namespace {

using runtime::RunResult;
using runtime::Value;
using ::testing::HasSubstr;
using namespace std::chrono_literals;

// The in-process twin of IceRemoteGroup::Measure in the test plugin (what the offerer runs).
class Measure : public runtime::UserState {
  void onEnter() override {
    auto blob = getInput<std::string>("blob");
    setOutput("length", static_cast<int>(blob.size()));
    setOutput("echo", blob);
    sendEvent("Done");
  }
};

std::string bigText(std::size_t bytes) {
  std::string s(bytes, 'x');
  for (std::size_t i = 0; i < bytes; i += 997)
    s[i] = static_cast<char>('a' + (i % 26));  // not all one byte: the copy is checked
  return s;
}

RunResult runMeasure(test::RuntimeHarness& h, runtime::RemoteStates* remote,
                     const std::string& blob) {
  auto chart = std::make_unique<runtime::Statechart>(h.program("IceMainGroup", "MeasureTop"));
  if (remote != nullptr) chart->setRemoteStates(remote);
  chart->start({{"blob", Value(blob)}});
  return chart->wait(60s);
}

TEST(IceLargeParams, SeveralMiBBothWaysGiveTheSameResultInOneProcessAndOverIce) {
  const std::string blob = bigText(3 * 1024 * 1024 + 17);
  test::RuntimeHarness local{{test::iceData()}};
  local.registry.add<Measure>("IceRemoteGroup", "Measure");
  RunResult here = runMeasure(local, nullptr, blob);
  ASSERT_TRUE(here.ok()) << here.reason;

  test::OfferersFixture f({"IceRemoteGroup"});
  test::RuntimeHarness h{{test::iceData()}};
  RunResult there = runMeasure(h, f.remote.get(), blob);
  ASSERT_TRUE(there.ok()) << there.reason;
  for (const RunResult* r : {&here, &there}) {
    EXPECT_EQ(r->endState, "Success");
    ASSERT_NE(test::output(*r, "length"), nullptr);
    EXPECT_EQ(*test::output(*r, "length")->get<std::int32_t>(), static_cast<int>(blob.size()));
    ASSERT_NE(test::output(*r, "echo"), nullptr);
    EXPECT_TRUE(*test::output(*r, "echo")->get<std::string>() == blob)
        << "the text came back changed";
  }
}

TEST(IceLargeParams, OverTheMessageLimitTheStateFailsNamingIt) {
  test::OfferersFixture f({"IceRemoteGroup"});
  // A caller whose limit is Ice's default, 1 MiB.
  Ice::InitializationData init;
  init.properties = Ice::createProperties();
  init.properties->setProperty("Ice.MessageSizeMax", "1024");
  init.properties->setProperty("Ice.Default.Locator", f.locator->proxy());
  Ice::CommunicatorHolder small(init);
  auto remote = std::make_unique<wire::IceRemoteStates>(small.communicator(),
                                                        std::set<std::string>{"IceRemoteGroup"});
  test::RuntimeHarness h{{test::iceData()}};
  auto start = std::chrono::steady_clock::now();
  RunResult r = runMeasure(h, remote.get(), bigText(2 * 1024 * 1024));
  EXPECT_LT(std::chrono::steady_clock::now() - start, 5s) << "no retries until a time-out";
  EXPECT_EQ(r.event, "Failure");
  EXPECT_THAT(r.reason, HasSubstr("the inputs of state 'IceRemoteGroup::Measure' take about 3 MiB "
                                  "on the wire, over Ice.MessageSizeMax (1024 KiB = 1 MiB)"));
  EXPECT_EQ(f.launcher->restarts(), 0) << "the offerer is alive: nothing to restart";
}

}  // namespace
}  // namespace scc
