// What "nobody answered" means to the first-tick rule: the cold first tick is repeated only while
// no solver answers at all. One solver answering ends it, whichever it is, and a solver that then
// still has no plan means the safe stop (docs/faults.md). Real solves in this process (a
// DirectLink); a deaf solver never gets its iterates. Short deadlines: a missing answer costs
// 20 ms.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "../fixtures/standing_state.hpp"
#include "in_process/direct_link.hpp"

namespace concord {
namespace {

/// A DirectLink whose solver `deaf` (-1: none; -2: every one) never gets its iterates.
class DeafLink : public coordinator::SolverLink {
 public:
  DeafLink(coordinator::SolverLink& inner, int deaf) : inner_(inner), deaf_(deaf) {}
  void send(int solver, const control::AdmmIterate& iterate) override {
    if (deaf_ != -2 && solver != deaf_) inner_.send(solver, iterate);
  }
  void receive(double max_wait_s) override { inner_.receive(max_wait_s); }

 private:
  coordinator::SolverLink& inner_;
  int deaf_;
};

struct Fixture {
  config::Scenario scenario = config::load_scenario(std::string(CONCORD_CONFIG_DIR) +
                                                    "/scenarios/quadruped_trot_distributed.yaml");
  coordinator::Coordinator coordinator{scenario};
  std::vector<std::unique_ptr<solver::SolverCore>> cores;
  std::unique_ptr<in_process::DirectLink> direct;
  std::unique_ptr<DeafLink> link;
  std::unique_ptr<coordinator::TickRunner> runner;
  control::RobotState state = test::standing_state(scenario, coordinator.robot());

  explicit Fixture(int deaf) {
    std::vector<solver::SolverCore*> pointers;
    for (const auto& name : scenario.solvers) {
      cores.push_back(std::make_unique<solver::SolverCore>(scenario.config, name));
      pointers.push_back(cores.back().get());
    }
    direct = std::make_unique<in_process::DirectLink>(coordinator, pointers);
    link = std::make_unique<DeafLink>(*direct, deaf);
    const coordinator::Deadlines deadlines{0.02, 0.02, 0.01, 0};
    runner = std::make_unique<coordinator::TickRunner>(coordinator, *link,
                                                       coordinator::Dispatch::kParallel, deadlines);
  }
  const control::TickRecord& tick(std::int64_t n) {
    state.time = 0.01 * static_cast<double>(n);
    EXPECT_EQ(runner->on_state(state, n), coordinator::TickRunner::Outcome::kCommand);
    return runner->record();
  }
  const control::HealthEvent* safe_stop_event() const {
    for (const auto& e : coordinator.health_events())
      if (e.kind == control::HealthKind::kSafeStop) return &e;
    return nullptr;
  }
};

TEST(FirstAnswers, NobodyAnsweringRepeatsTheColdFirstTick) {
  Fixture f(-2);
  for (std::int64_t n = 0; n < 3; ++n) {
    const control::TickRecord& r = f.tick(n);
    EXPECT_EQ(r.stop_reason, control::StopReason::kSolverTimeout);
    EXPECT_EQ(r.missing_answers, 2);
    EXPECT_TRUE(f.coordinator.first_tick()) << "tick " << n;
    EXPECT_FALSE(f.coordinator.safe_stop()) << "no solver has answered: no plan is missing yet";
  }
}

// Whichever solver stays silent (the front is first in the scenario's list, the hind last).
class OneSolverDeaf : public ::testing::TestWithParam<int> {};

TEST_P(OneSolverDeaf, TheOtherAnsweringEndsTheFirstTickAndTheMissingPlanIsTheSafeStop) {
  const int deaf = GetParam();
  Fixture f(deaf);
  const control::TickRecord& first = f.tick(0);
  EXPECT_EQ(first.stop_reason, control::StopReason::kSolverTimeout);
  EXPECT_EQ(first.missing_answers, 1);
  EXPECT_FALSE(f.coordinator.first_tick()) << "a solver answered: the first tick is over";
  EXPECT_FALSE(f.coordinator.safe_stop());
  f.tick(1);
  ASSERT_TRUE(f.coordinator.safe_stop()) << "the deaf solver has no plan after the first tick";
  const control::HealthEvent* e = f.safe_stop_event();
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->subject, f.scenario.solvers[deaf]);
  EXPECT_EQ(e->detail, f.scenario.solvers[deaf] +
                           " has not answered usably since the start: it has no plan (plan_hold "
                           "0.30 s)");
}

INSTANTIATE_TEST_SUITE_P(FrontOrHind, OneSolverDeaf, ::testing::Values(0, 1));

}  // namespace
}  // namespace concord
