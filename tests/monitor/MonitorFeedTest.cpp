// The monitor's feed (scc/monitor/MonitorFeed.h): what is active is always exact, records are
// sampled at the rate asked, the selected state's values always come, a page that asks again
// gets only what is new, and remote visits' states show while their remote state is active.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "scc/monitor/MonitorFeed.h"

namespace scc::monitor {
namespace {

TEST(MonitorFeed, WhatIsActiveIsExactWhateverTheRate) {
  MonitorFeed feed(MonitorFeed::Options{.recordsPerSecond = 10, .keep = 100});
  for (int k = 0; k < 100000; ++k) {
    feed.entered("Top/Count");
    feed.left("Top/Count");
  }
  feed.entered("Top");
  feed.entered("Top/Done");
  EXPECT_EQ(feed.since(0).active, (std::vector<std::string>{"Top", "Top/Done"}));
}

// A remote visit's states show under the remote state while it is active, and go with it; a
// report that comes after the state was left (it crossed the end on the wire) is dropped.
TEST(MonitorFeed, ARemoteVisitsStatesShowWhileItsStateIsActive) {
  MonitorFeed feed;
  feed.entered("Top");
  feed.entered("Top/Away");
  feed.remoteActive("Top/Away", {"Top/Away", "Top/Away/First"});
  EXPECT_EQ(feed.since(0).active, (std::vector<std::string>{"Top", "Top/Away", "Top/Away/First"}));
  feed.remoteActive("Top/Away", {"Top/Away", "Top/Away/Second", "Top/Away/Second/Deep"});
  EXPECT_EQ(feed.since(0).active, (std::vector<std::string>{"Top", "Top/Away", "Top/Away/Second",
                                                            "Top/Away/Second/Deep"}));
  feed.left("Top/Away");
  EXPECT_EQ(feed.since(0).active, (std::vector<std::string>{"Top"}));
  feed.remoteActive("Top/Away", {"Top/Away", "Top/Away/Third"});
  EXPECT_EQ(feed.since(0).active, (std::vector<std::string>{"Top"}));
}

TEST(MonitorFeed, RecordsAreSampledAtTheRateAsked) {
  MonitorFeed feed(MonitorFeed::Options{.recordsPerSecond = 100, .keep = 1000});
  int taken = 0;
  auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < std::chrono::milliseconds(300)) {
    if (feed.wantsRecord("transition", "Top")) {
      feed.record(R"({"kind":"transition"})");
      ++taken;
    }
  }
  // 300 ms at 100 a second is 30, plus the burst of a tenth of a second (10).
  EXPECT_GE(taken, 20);
  EXPECT_LE(taken, 45);
  EXPECT_GT(feed.since(0).skipped, 1000U) << "a fast loop's records were not left out";
}

TEST(MonitorFeed, TheSelectedStatesValuesComeBeyondTheRate) {
  MonitorFeed feed(MonitorFeed::Options{.recordsPerSecond = 1, .keep = 100});
  feed.select("Top/Count");
  int taken = 0;
  for (int k = 0; k < 50; ++k)
    taken += feed.wantsRecord("state.entered", "Top/Count") ? 1 : 0;
  EXPECT_EQ(taken, 50);
  EXPECT_FALSE(feed.wantsRecord("state.entered", "Top/Other") &&
               feed.wantsRecord("state.entered", "Top/Other"))
      << "the rate of 1 a second lets two other records through at once";
}

TEST(MonitorFeed, APageGetsOnlyWhatIsNewAndOnlyWhatIsKept) {
  MonitorFeed feed(MonitorFeed::Options{.recordsPerSecond = 1e9, .keep = 3});
  for (int k = 1; k <= 5; ++k)
    feed.record("{\"n\":" + std::to_string(k) + "}");
  MonitorFeed::Snapshot all = feed.since(0);
  EXPECT_EQ(all.seq, 5U);
  EXPECT_EQ(all.records, (std::vector<std::string>{R"({"n":3})", R"({"n":4})", R"({"n":5})"}));
  EXPECT_EQ(feed.since(4).records, (std::vector<std::string>{R"({"n":5})"}));
  EXPECT_TRUE(feed.since(5).records.empty());
  feed.finish(R"({"event":"Success"})");
  EXPECT_EQ(feed.since(5).finished, R"({"event":"Success"})");
}

}  // namespace
}  // namespace scc::monitor
