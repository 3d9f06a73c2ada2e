// The force/torque sensors' low-pass (scc/sim/WrenchFilter.h): a spike in, a smooth reading out.
#include "scc/sim/WrenchFilter.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace scc::sim {
namespace {

WrenchFilter::Sample force(double fz) {
  WrenchFilter::Sample s = WrenchFilter::Sample::Zero();
  s(2) = fz;
  s(3) = 0.1 * fz;  // a torque along, to see both halves filtered alike
  return s;
}

TEST(WrenchFilter, ASingleStepSpikeIsSpreadOverTheWindowAndThenGone) {
  WrenchFilter filter(16);
  for (int i = 0; i < 16; ++i)
    filter.add(force(3.6));
  EXPECT_NEAR(filter.reading()(2), 3.6, 1e-12);
  filter.add(force(14.3));  // one step's jitter of quickstep, as seen at the iCub's wrist
  EXPECT_NEAR(filter.reading()(2), 3.6 + (14.3 - 3.6) / 16, 1e-12);
  EXPECT_NEAR(filter.reading()(3), 0.36 + (1.43 - 0.36) / 16, 1e-12);
  for (int i = 0; i < 15; ++i) {
    filter.add(force(3.6));
    EXPECT_LT(filter.reading()(2), 4.3);  // never near the spike
  }
  filter.add(force(3.6));
  EXPECT_NEAR(filter.reading()(2), 3.6, 1e-12);  // out of the window
}

TEST(WrenchFilter, AStepInTheLoadIsFollowedWithinTheWindow) {
  WrenchFilter filter(10);
  for (int i = 0; i < 10; ++i)
    filter.add(force(3.6));
  for (int i = 1; i <= 10; ++i) {
    filter.add(force(13.6));
    EXPECT_NEAR(filter.reading()(2), 3.6 + i, 1e-12);  // a ramp over the window
  }
}

TEST(WrenchFilter, StartsFromTheSamplesItHasAndAWindowOfOnePassesThrough) {
  WrenchFilter filter(16);
  EXPECT_TRUE(filter.reading().isZero());  // nothing measured yet
  filter.add(force(2.0));
  filter.add(force(4.0));
  EXPECT_NEAR(filter.reading()(2), 3.0, 1e-12);  // the mean so far, not diluted by zeros
  WrenchFilter none(1);
  none.add(force(14.3));
  EXPECT_NEAR(none.reading()(2), 14.3, 1e-12);
  EXPECT_THROW(WrenchFilter(0), std::invalid_argument);
}

}  // namespace
}  // namespace scc::sim
