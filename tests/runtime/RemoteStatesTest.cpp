// A RemoteState whose group runs elsewhere goes through the RemoteStates interface: its inputs
// go out, its end event and outputs come back, a dead process is a Failure, and breaking the
// parent breaks the remote visit.
#include <atomic>
#include <thread>

#include "RuntimeHarness.h"
#include "scc/runtime/RemoteStates.h"

namespace scc {
namespace {

using runtime::RemoteStates;
using runtime::RunResult;
using runtime::Value;

// Stands in for another process: answers from its own thread after a few milliseconds.
class FakeOfferer : public RemoteStates {
 public:
  enum class Mode { Answer, Die, Hang };
  explicit FakeOfferer(Mode mode) : mode_(mode) {}
  ~FakeOfferer() override {
    for (auto& t : threads_)
      t.join();
  }
  bool isRemote(const std::string& group) const override { return group == "RemoteCalleeGroup"; }
  std::uint64_t enter(const std::string& group, const std::string& state, const Parameters& inputs,
                      Done done) override {
    entered = group + "/" + state;
    int n = 0;
    for (const auto& [name, v] : inputs) {
      if (name == "n") n = *v.get<std::int32_t>();
    }
    if (mode_ == Mode::Hang) return 7;
    threads_.emplace_back([this, n, done] {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      if (mode_ == Mode::Answer) done("Done", {{"doubled", Value(std::int32_t{2 * n})}}, "");
      if (mode_ == Mode::Die) done("Failure", {}, "the offerer of RemoteCalleeGroup died");
    });
    return 7;
  }
  void breakVisit(std::uint64_t handle) override { broken = handle; }

  std::string entered;
  std::atomic<std::uint64_t> broken{0};

 private:
  Mode mode_;
  std::vector<std::thread> threads_;
};

RunResult runWith(test::RuntimeHarness& h, FakeOfferer& offerer) {
  auto chart = std::make_unique<runtime::Statechart>(h.program("RemoteCallerGroup", "RemoteTop"));
  chart->setRemoteStates(&offerer);
  chart->start({});
  return chart->wait(std::chrono::seconds(10));
}

TEST(RemoteStates, InputsGoOutAndOutputsReachTheParent) {
  test::RuntimeHarness h{{test::runtimeData("RuntimeTests")}};
  FakeOfferer offerer(FakeOfferer::Mode::Answer);
  RunResult r = runWith(h, offerer);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(offerer.entered, "RemoteCalleeGroup/Doubler");
  EXPECT_EQ(r.endState, "Success");
  ASSERT_NE(test::output(r, "result"), nullptr);
  EXPECT_EQ(*test::output(r, "result")->get<std::int32_t>(), 42);
  EXPECT_EQ(offerer.broken.load(), 0U);
}

TEST(RemoteStates, ADeadOffererIsAFailureInTheParent) {
  test::RuntimeHarness h{{test::runtimeData("RuntimeTests")}};
  FakeOfferer offerer(FakeOfferer::Mode::Die);
  RunResult r = runWith(h, offerer);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.endState, "Failed") << "the Failure transition of the parent was taken";
}

TEST(RemoteStates, LeavingTheParentBreaksTheRemoteVisit) {
  test::RuntimeHarness h{{test::runtimeData("RuntimeTests")}};
  FakeOfferer offerer(FakeOfferer::Mode::Hang);
  RunResult r = runWith(h, offerer);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.endState, "TooSlow");
  EXPECT_EQ(offerer.broken.load(), 7U) << "breakVisit was called with the visit's handle";
}

}  // namespace
}  // namespace scc
