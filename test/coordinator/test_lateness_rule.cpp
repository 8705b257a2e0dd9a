// The lateness rule on its own (test_tick_lateness runs it inside the TickRunner on real solves):
// a tick longer than the period is late, named once per simulated second with the count; when the
// mean of a full window of 0.5 s exceeds the period, the safe stop.
#include <gtest/gtest.h>

#include "coordinator/fault_rules/lateness.hpp"

namespace concord {
namespace {

using coordinator::Lateness;

TEST(Lateness, ATickWithinThePeriodIsNotLate) {
  Lateness rule(0.01);  // 100 Hz: a window of 50 ticks
  for (int n = 0; n < 200; ++n) {
    const Lateness::Verdict v = rule.judge(0.0099, 0.01 * n, n);
    EXPECT_TRUE(v.late_line.empty());
    EXPECT_TRUE(v.stop_why.empty());
  }
  EXPECT_EQ(rule.late_ticks(), 0);
}

TEST(Lateness, LateTicksAreNamedOncePerSecondWithTheirCount) {
  Lateness rule(0.01);
  int lines = 0;
  // Every tenth tick late (20 ms), the others 5 ms: the mean stays under the period.
  for (int n = 0; n < 300; ++n) {
    const bool late = n % 10 == 0;
    const Lateness::Verdict v = rule.judge(late ? 0.020 : 0.005, 0.01 * n, n);
    EXPECT_TRUE(v.stop_why.empty()) << n;
    if (v.late_line.empty()) continue;
    ++lines;
    if (n == 0) {
      EXPECT_EQ(v.late_line,
                "tick 0 took 20.0 ms, over the 10.0 ms control period (1 late since the last such "
                "line; the last 1 ticks 20.0 ms on average)");
    } else {
      EXPECT_NE(v.late_line.find("(10 late since the last such line"), std::string::npos)
          << v.late_line;
    }
  }
  EXPECT_EQ(rule.late_ticks(), 30);
  EXPECT_EQ(lines, 3);  // at t = 0, 1 and 2 s
}

TEST(Lateness, AFullWindowLongerThanThePeriodOnAverageMeansTheSafeStop) {
  Lateness rule(0.01);
  for (int n = 0; n < 49; ++n) {
    EXPECT_TRUE(rule.judge(0.011, 0.01 * n, n).stop_why.empty()) << "window not full at " << n;
  }
  const Lateness::Verdict v = rule.judge(0.011, 0.49, 49);
  EXPECT_EQ(v.stop_why,
            "the last 50 ticks took 11.0 ms on average, longer than the 10.0 ms control period: "
            "the round trip to the solvers outgrows it, the commands come too late");
}

}  // namespace
}  // namespace concord
