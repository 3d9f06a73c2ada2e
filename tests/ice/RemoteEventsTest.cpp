// Events sent to remote instances: an event for a state that was already left is
// dropped, and 8 threads that send events to remote instances at once take each transition
// exactly once. Chain (tests/ice/data) is S0 -E1-> S1 -E2-> ... S7 -E8-> Done; every state
// it enters adds one to `count`, so a skipped transition shows as a count below 8, and one taken
// twice as a Failure: its source's outputs were reset when it was first left, so the target,
// entered again, would lack its required input `count`.
#include <atomic>
#include <condition_variable>

#include "OfferersFixture.h"

namespace scc {
namespace {

using namespace std::chrono_literals;

struct Ending {
  std::string event;
  std::optional<std::int32_t> count;
  bool done = false;
};

class Endings {
 public:
  explicit Endings(std::size_t n) : endings_(n) {}
  runtime::RemoteStates::Done callback(std::size_t k) {
    return [this, k](const std::string& event, runtime::RemoteStates::Parameters outputs,
                     const std::string&) {
      std::lock_guard lock(mutex_);
      Ending& e = endings_[k];
      EXPECT_FALSE(e.done) << "visit " << k << " ended twice";
      e.event = event;
      for (const auto& [name, v] : outputs) {
        if (name == "count") e.count = *v.get<std::int32_t>();
      }
      e.done = true;
      changed_.notify_all();
    };
  }
  bool waitAll(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    return changed_.wait_for(lock, timeout, [this] {
      for (const Ending& e : endings_) {
        if (!e.done) return false;
      }
      return true;
    });
  }
  bool done(std::size_t k) {
    std::lock_guard lock(mutex_);
    return endings_[k].done;
  }
  Ending at(std::size_t k) {
    std::lock_guard lock(mutex_);
    return endings_[k];
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Ending> endings_;
};

TEST(IceRemoteEvents, EventsForAStateAlreadyLeftAreDropped) {
  test::OfferersFixture f({"IceRemoteGroup"});
  Endings endings(2);
  std::uint64_t chain = f.remote->enter("IceRemoteGroup", "Chain", {}, endings.callback(0));
  // The offerer takes events once the visit has started there.
  ASSERT_TRUE(test::eventually([&] { return f.remote->sendEvent(chain, "E2", {}); }))
      << "the visit did not start";
  // E2 came while S0 was active, which has no transition for it: dropped. Then each event once
  // in order, each followed by a late copy for the state it just left: dropped too.
  for (int k = 1; k <= 8; ++k) {
    std::string e = "E" + std::to_string(k);
    ASSERT_TRUE(f.remote->sendEvent(chain, e, {})) << e;
    if (k < 8) {
      EXPECT_TRUE(f.remote->sendEvent(chain, e, {}))
          << "the late " << e << " still reaches the offerer";
    }
  }
  ASSERT_TRUE(test::eventually([&] { return endings.done(0); })) << "Chain did not reach Done";
  EXPECT_EQ(endings.at(0).event, "Done");
  EXPECT_EQ(endings.at(0).count, 8) << "each state of the chain was entered once";
  EXPECT_FALSE(f.remote->sendEvent(chain, "E1", {}))
      << "an event for a visit that ended is dropped";

  // A visit the caller broke takes no events either.
  std::uint64_t broken = f.remote->enter("IceRemoteGroup", "Chain", {}, endings.callback(1));
  ASSERT_TRUE(test::eventually([&] { return f.remote->sendEvent(broken, "E1", {}); }));
  f.remote->breakVisit(broken);
  EXPECT_FALSE(f.remote->sendEvent(broken, "E2", {}));
  std::this_thread::sleep_for(50ms);
  EXPECT_FALSE(endings.done(1)) << "a broken visit does not report an end";
  EXPECT_EQ(f.remote->openVisits(), 0U);
}

TEST(IceRemoteEvents, EightThreadsTakeEachTransitionOnce) {
  constexpr std::size_t kVisits = 8;
  constexpr int kThreads = 8;
  test::OfferersFixture f({"IceRemoteGroup"});
  Endings endings(kVisits);
  std::vector<std::uint64_t> handles;
  for (std::size_t v = 0; v < kVisits; ++v)
    handles.push_back(f.remote->enter("IceRemoteGroup", "Chain", {}, endings.callback(v)));
  // Thread k sends only E<k>, to every visit, again and again until the visit is over: while
  // S<k-1> is active its copies race each other (one takes the transition, the others find
  // their state left); at any other time they find no transition. Either way they are dropped.
  std::atomic<long> sent{0};
  std::vector<std::thread> threads;
  for (int k = 1; k <= kThreads; ++k) {
    threads.emplace_back([&, k] {
      const std::string event = "E" + std::to_string(k);
      auto until = std::chrono::steady_clock::now() + 20s;
      bool open = true;
      while (open && std::chrono::steady_clock::now() < until) {
        open = false;
        for (std::size_t v = 0; v < kVisits; ++v) {
          if (endings.done(v)) continue;
          open = true;
          f.remote->sendEvent(handles[v], event, {});
          sent.fetch_add(1);
        }
      }
    });
  }
  for (auto& t : threads)
    t.join();
  ASSERT_TRUE(endings.waitAll(5s)) << "not every Chain reached Done";
  for (std::size_t v = 0; v < kVisits; ++v) {
    Ending e = endings.at(v);
    EXPECT_EQ(e.event, "Done") << "visit " << v;
    EXPECT_EQ(e.count, 8) << "visit " << v
                          << ": a transition was taken more than once, or one was skipped";
    EXPECT_FALSE(f.remote->sendEvent(handles[v], "E8", {}));
  }
  EXPECT_GT(sent.load(), static_cast<long>(kVisits) * 8)
      << "the threads raced (more events than transitions)";
  EXPECT_EQ(f.remote->openVisits(), 0U);
}

}  // namespace
}  // namespace scc
