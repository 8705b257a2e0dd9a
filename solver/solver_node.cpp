#include "solver/solver_node.hpp"

#include "common/clock/clock.hpp"
#include "common/messages/translate.hpp"
#include "concord/lcm/channels.hpp"
#include "concord/lcm/receive.hpp"

namespace concord::solver {

SolverNode::SolverNode(lcm::LCM& lcm, SolverCore& core, Output events, std::int64_t run_id)
    : lcm_(lcm),
      core_(core),
      events_(std::move(events)),
      run_id_(run_id),
      in_channel_(channels::admm_iterate(core.subsystem())),
      out_channel_(channels::subsystem_solution(core.subsystem())),
      filter_(run_id) {
  subscription_ = lcm_.subscribe(in_channel_, &SolverNode::on_iterate, this);
}

SolverNode::~SolverNode() { lcm_.unsubscribe(subscription_); }

void SolverNode::on_iterate(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  const auto received = clock::Steady::now();
  const double received_cpu = clock::process_cpu_seconds();
  auto event = [&](const std::string& line) {
    if (events_) events_(line);
  };
  // Drops are counted always, told for the first ones and then for every 100th (a flood of bad
  // messages must not flood the log).
  auto dropped = [&](const std::string& line) {
    const std::uint64_t n = filter_.total_dropped();
    if (kDropLines.tells(n))
      event(line +
            (kDropLines.last_one_by_one(n) ? " (from now on every 100th drop is told)" : "") +
            " [" + std::to_string(n) + " dropped so far]");
  };
  const int stages = core_.problem().num_stages() + 1;
  const lcmutil::Receipt r =
      lcmutil::receive(filter_, in_channel_, rbuf->data, rbuf->data_size, in_msg_, stages,
                       core_.robot_nq(), core_.robot_nv(), core_.robot_feet());
  if (r.undecodable) {
    dropped("dropped an undecodable iterate: " + r.error);
    return;
  }
  const lcmutil::Verdict verdict = r.verdict;
  if (verdict == lcmutil::Verdict::kForeign) {
    dropped("dropped an iterate of another run (seq " + std::to_string(in_msg_.seq) + ", run id " +
            std::to_string(in_msg_.run_id) + ", this run's " + std::to_string(run_id_) + ")");
    return;
  }
  if (verdict != lcmutil::Verdict::kOk) {
    dropped(std::string("dropped a ") + lcmutil::to_string(verdict) + " iterate (seq " +
            std::to_string(in_msg_.seq) + "): " + filter_.counts(in_channel_).last_error);
    return;
  }
  if (in_msg_.subsystem != core_.subsystem()) return;
  messages::from_message(in_msg_, iterate_);
  const control::SubsystemSolution& answer = core_.solve(iterate_);
  messages::to_message(answer, out_msg_);
  out_msg_.utime = clock::wall_utime();
  out_msg_.seq = seq_++;
  out_msg_.run_id = run_id_;
  // From receiving the iterate to publishing: decoding and encoding included.
  out_msg_.receive_to_send = clock::seconds_since(received);
  out_msg_.receive_to_send_cpu = std::max(0.0, clock::process_cpu_seconds() - received_cpu);
  lcm_.publish(out_channel_, &out_msg_);
  if (!answer.usable) {
    event("tick " + std::to_string(answer.tick) + " iteration " + std::to_string(answer.iteration) +
          ": Ipopt returned " + core_.last_result().status_text + " (unusable iterate)");
  }
}

void SolverNode::spin_once(int timeout_ms) { lcm_.handleTimeout(timeout_ms); }

void SolverNode::run(const std::atomic<bool>& stop) {
  while (!stop.load()) spin_once(100);
}

std::string SolverNode::summary() const {
  return "answered " + std::to_string(core_.answered()) + " iterates, dropped " +
         std::to_string(filter_.total_dropped()) + " messages (" +
         std::to_string(filter_.total_foreign()) + " of another run)\n" +
         core_.one_iteration_calls().summary() + "\n" +
         kkt_summary(core_.solver().kkt_cache_stats());
}

}  // namespace concord::solver
