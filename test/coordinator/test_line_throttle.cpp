// The line throttle of the fault rules' health lines: the first occurrence and then one line per
// period of simulated time, each with the count it stands for.
#include <gtest/gtest.h>

#include "coordinator/fault_rules/line_throttle.hpp"

namespace concord {
namespace {

TEST(LineThrottle, OneLinePerPeriodWithTheCount) {
  coordinator::LineThrottle throttle(1.0);
  EXPECT_EQ(throttle.count(5.0), 1);
  EXPECT_EQ(throttle.count(5.5), 0);
  EXPECT_EQ(throttle.count(5.99), 0);
  EXPECT_EQ(throttle.count(6.0), 3);  // 5.5, 5.99 and 6.0
  EXPECT_EQ(throttle.count(9.0), 1);
}

}  // namespace
}  // namespace concord
