// The first-tick rule: cold until a tick in which some solver answered; the command is held until
// then; a reset starts over.
#include <gtest/gtest.h>

#include "coordinator/fault_rules/first_tick.hpp"

namespace concord {
namespace {

TEST(FirstTick, ColdUntilSomeSolverAnswered) {
  coordinator::FirstTick rule;
  EXPECT_TRUE(rule.cold());
  EXPECT_FALSE(rule.have_command());
  rule.end_tick(/*nobody_answered=*/true);
  EXPECT_TRUE(rule.cold()) << "retried cold";
  EXPECT_FALSE(rule.have_command());
  rule.end_tick(false);
  EXPECT_FALSE(rule.cold());
  EXPECT_TRUE(rule.have_command());
  rule.end_tick(true);  // a later tick without answers does not make it cold again
  EXPECT_FALSE(rule.cold());
  EXPECT_TRUE(rule.have_command());
  rule.reset();
  EXPECT_TRUE(rule.cold());
  EXPECT_FALSE(rule.have_command());
}

}  // namespace
}  // namespace concord
