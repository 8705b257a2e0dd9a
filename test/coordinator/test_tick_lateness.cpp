// The coordinator's lateness rule (TickRunner, realtime): a tick longer than the control period is
// named on the health channel, and when the ticks of the last 0.5 s took longer than the period on
// average the command is the safe stop. Real solves in this process (a DirectLink); the control
// period is set far below what two Ipopt calls take (1 kHz), which is what a round trip that
// outgrows the period looks like to the coordinator. In lockstep no tick is ever late.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "../fixtures/standing_state.hpp"
#include "in_process/direct_link.hpp"

namespace concord {
namespace {

struct LatenessFixture {
  config::Scenario scenario = load();
  coordinator::Coordinator coordinator{scenario};
  std::vector<std::unique_ptr<solver::SolverCore>> cores;
  std::vector<solver::SolverCore*> pointers;
  std::unique_ptr<in_process::DirectLink> link;

  static config::Scenario load() {
    config::Scenario sc = config::load_scenario(std::string(CONCORD_CONFIG_DIR) +
                                                "/scenarios/quadruped_trot_distributed.yaml");
    sc.mpc_rate = 1000;  // Hz: a 1 ms period, far shorter than a tick's two Ipopt calls
    return sc;
  }
  LatenessFixture() {
    for (const auto& name : scenario.solvers) {
      cores.push_back(std::make_unique<solver::SolverCore>(scenario.config, name));
      pointers.push_back(cores.back().get());
    }
    link = std::make_unique<in_process::DirectLink>(coordinator, pointers);
  }
  bool has(control::HealthKind kind) const {
    const auto& events = coordinator.health_events();
    return std::any_of(events.begin(), events.end(),
                       [&](const control::HealthEvent& e) { return e.kind == kind; });
  }
};

TEST(TickLateness, LateTicksAreNamedAndTooManyMeanTheSafeStop) {
  LatenessFixture f;
  const coordinator::Deadlines deadlines = coordinator::Deadlines::realtime(f.scenario);
  ASSERT_DOUBLE_EQ(deadlines.period, 1e-3);
  coordinator::TickRunner runner(f.coordinator, *f.link, coordinator::Dispatch::kParallel,
                                 deadlines);
  control::RobotState state = test::standing_state(f.scenario, f.coordinator.robot());
  const auto window = static_cast<std::int64_t>(coordinator::TickRunner::kLateWindow * 1000);
  std::int64_t late_lines = 0, stop_tick = -1;
  for (std::int64_t n = 0; n <= window && stop_tick < 0; ++n) {
    state.time = 1e-3 * static_cast<double>(n);
    ASSERT_EQ(runner.on_state(state, n), coordinator::TickRunner::Outcome::kCommand);
    if (n == 0) {
      EXPECT_EQ(runner.late_ticks(), 0);  // the cold first tick is not judged
      continue;
    }
    late_lines += f.has(control::HealthKind::kLate) ? 1 : 0;
    if (n == 1) {
      EXPECT_TRUE(f.has(control::HealthKind::kLate)) << "the first late tick is named";
    }
    if (f.coordinator.safe_stop()) {
      stop_tick = n;
      EXPECT_TRUE(f.has(control::HealthKind::kSafeStop));
    }
  }
  // Every judged tick was late; the safe stop came with the one that filled the window.
  EXPECT_EQ(stop_tick, window);
  EXPECT_EQ(runner.late_ticks(), stop_tick);
  EXPECT_EQ(runner.fallbacks(), 0);
  // One line per simulated second with the count: ticks 1 ms apart, so only the first.
  EXPECT_EQ(late_lines, 1);
}

TEST(TickLateness, InLockstepNoTickIsLate) {
  LatenessFixture f;
  coordinator::TickRunner runner(f.coordinator, *f.link, coordinator::Dispatch::kParallel,
                                 coordinator::Deadlines::lockstep(f.scenario));
  control::RobotState state = test::standing_state(f.scenario, f.coordinator.robot());
  for (std::int64_t n = 0; n < 20; ++n) {
    state.time = 1e-3 * static_cast<double>(n);
    runner.on_state(state, n);
    EXPECT_FALSE(f.has(control::HealthKind::kLate));
  }
  EXPECT_EQ(runner.late_ticks(), 0);
  EXPECT_FALSE(f.coordinator.safe_stop());
}

// At a real-time factor f every realtime wait is 1 / f times as long in wall-clock time: ticks
// that were all late at 1 are on time at a factor that gives them a second each.
TEST(TickLateness, ARealTimeFactorScalesTheWaitsAndThePeriod) {
  LatenessFixture f;
  const auto half = coordinator::Deadlines::realtime(f.scenario, 0.5);
  EXPECT_DOUBLE_EQ(half.period, 2e-3);
  EXPECT_DOUBLE_EQ(half.answer, 3e-3);
  EXPECT_DOUBLE_EQ(half.resend, 1e-3);
  EXPECT_THROW(coordinator::Deadlines::realtime(f.scenario, 0), std::invalid_argument);
  EXPECT_THROW(coordinator::Deadlines::realtime(f.scenario, std::nan("")), std::invalid_argument);
  coordinator::TickRunner runner(f.coordinator, *f.link, coordinator::Dispatch::kParallel,
                                 coordinator::Deadlines::realtime(f.scenario, 1e-3));
  control::RobotState state = test::standing_state(f.scenario, f.coordinator.robot());
  for (std::int64_t n = 0; n < 20; ++n) {
    state.time = 1e-3 * static_cast<double>(n);
    runner.on_state(state, n);
  }
  EXPECT_EQ(runner.late_ticks(), 0);
  EXPECT_FALSE(f.has(control::HealthKind::kLate));
}

}  // namespace
}  // namespace concord
