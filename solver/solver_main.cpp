// concord_solver: one subsystem's OCP and its Ipopt instance, answering every ADMM iterate
// addressed to it (channel ADMM_ITERATE_<NAME>) with one call and a subsystem_solution_t.
#include <lcm/lcm-cpp.hpp>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <string>

#include "common/config/config.hpp"
#include "concord/lcm/channels.hpp"
#include "concord/lcm/decode.hpp"
#include "concord/lcm/lcm_url.hpp"
#include "concord/lcm/message_filter.hpp"
#include "solver/iterate_io.hpp"

using namespace concord;

namespace {

/// CPU time of this process (all its threads), s: what the solver computed, without the time it
/// waited for a core (several solvers on fewer cores).
double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}
volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) { g_stop = 1; }

/// Where the time of the one-iteration Ipopt calls went (means).
struct CallTotals {
  void add(const solver::SolveResult& r, const solver::KktFactorCacheStats& before,
           const solver::KktFactorCacheStats& after) {
    ++calls;
    wall += r.wall_time;
    eval += r.eval_time;
    points += r.evaluations;
    factorizations += after.factorizations - before.factorizations;
    factor += after.factorize_seconds - before.factorize_seconds;
    backsolve += after.solve_seconds - before.solve_seconds;
  }
  std::string summary() const {
    const double n = calls > 0 ? static_cast<double>(calls) : 1.0;
    char text[400];
    const int used =
        std::snprintf(text, sizeof text,
                      "%ld one-iteration calls, mean %.2f ms = evaluation %.2f ms (%.2f points) + ",
                      calls, 1e3 * wall / n, 1e3 * eval / n, static_cast<double>(points) / n);
    const std::size_t at = used > 0 ? static_cast<std::size_t>(used) : 0;
    if (factorizations == 0) {  // Ipopt's own MUMPS interface: its factorization not timed apart
      std::snprintf(text + at, sizeof text - at, "Ipopt and MUMPS %.2f ms",
                    1e3 * (wall - eval) / n);
    } else {
      std::snprintf(text + at, sizeof text - at,
                    "KKT factorization %.2f + back-solves %.2f + Ipopt's own work %.2f ms",
                    1e3 * factor / n, 1e3 * backsolve / n,
                    1e3 * (wall - eval - factor - backsolve) / n);
    }
    return text;
  }
  long calls = 0, points = 0, factorizations = 0;
  double wall = 0, eval = 0, factor = 0, backsolve = 0;
};

void usage() {
  std::printf(
      "usage: concord_solver --config FILE --subsystem NAME [--lcm-url URL] [--threads T] "
      "[--linear-solver S] [--quiet]\n"
      "Builds the subsystem's OCP once, then answers each admm_iterate_t on ADMM_ITERATE_<NAME> "
      "with one\n"
      "warm-started Ipopt call (as many iterations as the iterate asks) and a subsystem_solution_t "
      "on\n"
      "SUBSYSTEM_SOLUTION_<NAME>. Runs until SIGINT/SIGTERM. LCM URL: --lcm-url, else "
      "$LCM_DEFAULT_URL.\n"
      "--linear-solver: Ipopt's KKT solver, riccati (default: the stage recursion, MUMPS where it "
      "does\n"
      "not apply), mumps-cached or mumps (docs/ocp.md).\n");
}

int64_t now_us() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}
}  // namespace

int main(int argc, char** argv) {
  std::string config_path, subsystem, url = lcmutil::lcm_url();
  int threads = 1;
  bool quiet = false;
  solver::SolverOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "concord_solver: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      usage();
      return 0;
    } else if (a == "--config") {
      config_path = next();
    } else if (a == "--subsystem") {
      subsystem = next();
    } else if (a == "--lcm-url") {
      url = next();
    } else if (a == "--threads") {
      threads = std::stoi(next());
    } else if (a == "--linear-solver") {
      options.linear_solver = next();
    } else if (a == "--quiet") {
      quiet = true;
    } else {
      std::fprintf(stderr, "concord_solver: unknown argument '%s' (see --help)\n", a.c_str());
      return 2;
    }
  }
  if (config_path.empty() || subsystem.empty()) {
    std::fprintf(stderr, "concord_solver: --config and --subsystem are required (see --help)\n");
    return 2;
  }
  try {
    const config::Config cfg = config::load(config_path);
    solver::OcpProblem problem(cfg, subsystem, threads);
    solver::SubsystemSolver solver(problem, options);
    const rbd::Model robot = rbd::build_model(cfg.robot.urdf, {{}, 1.0, cfg.robot.feet});
    lcm::LCM lcm(url);
    if (!lcm.good()) throw std::runtime_error("cannot open LCM at " + url);
    const std::string in_channel = channels::admm_iterate(subsystem);
    const std::string out_channel = channels::subsystem_solution(subsystem);
    lcmutil::MessageFilter filter;
    concord::admm_iterate_t msg;
    concord::subsystem_solution_t out;
    int64_t seq = 0, answered = 0, last_tick = -1;
    CallTotals one_iteration;  // the warm one-iteration calls (not the cold first tick's)
    struct Handler {
      void handle(const lcm::ReceiveBuffer* rbuf, const std::string&) {
        pending = true;
        bytes.assign(static_cast<const char*>(rbuf->data),
                     static_cast<const char*>(rbuf->data) + rbuf->data_size);
        received = std::chrono::steady_clock::now();
        received_cpu = process_cpu_seconds();
      }
      bool pending = false;
      std::string bytes;
      std::chrono::steady_clock::time_point received;
      double received_cpu = 0;
    } handler;
    lcm.subscribe(in_channel, &Handler::handle, &handler);
    std::signal(SIGINT, on_signal);
    std::signal(SIGTERM, on_signal);
    if (!quiet) {
      std::printf(
          "concord_solver[%s]: %d stages, %d variables per stage, n = %d, m = %d; listening on "
          "%s\n",
          subsystem.c_str(), problem.num_stages(), problem.stage_size(), problem.num_variables(),
          problem.num_constraints(), in_channel.c_str());
      std::fflush(stdout);
    }
    while (!g_stop) {
      if (lcm.handleTimeout(100) <= 0 || !handler.pending) continue;
      handler.pending = false;
      if (auto err =
              lcmutil::decode(handler.bytes.data(), static_cast<int>(handler.bytes.size()), msg)) {
        filter.reject(in_channel, *err);
        std::fprintf(stderr, "concord_solver[%s]: dropped an undecodable iterate: %s\n",
                     subsystem.c_str(), err->c_str());
        continue;
      }
      const auto verdict =
          filter.classify(in_channel, msg.seq,
                          lcmutil::validate(msg, problem.num_stages() + 1, robot.nq, robot.nv,
                                            static_cast<int>(cfg.robot.feet.size())));
      if (verdict != lcmutil::Verdict::kOk) {
        std::fprintf(stderr, "concord_solver[%s]: dropped a %s iterate (seq %lld): %s\n",
                     subsystem.c_str(), lcmutil::to_string(verdict),
                     static_cast<long long>(msg.seq), filter.counts(in_channel).last_error.c_str());
        continue;
      }
      if (msg.subsystem != subsystem) continue;
      if (msg.tick < last_tick) {
        // A new coordinator (or a reset) starts its ticks again: start cold.
        solver.reset();
      }
      last_tick = msg.tick;
      const solver::VectorX x_prev = solver.has_solution() ? solver.x() : solver::VectorX();
      const solver::CallSettings call = solver::apply_iterate(msg, problem, x_prev);
      solver.set_max_iterations(call.max_ipopt_iterations);
      solver.set_time_budget(call.time_budget);
      const solver::KktFactorCacheStats before = solver.kkt_cache_stats();
      const solver::SolveResult r = solver.solve();
      if (call.max_ipopt_iterations == 1) one_iteration.add(r, before, solver.kkt_cache_stats());
      solver::fill_solution(msg, problem, solver, r, out);
      out.utime = now_us();
      out.seq = seq++;
      out.receive_to_send =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - handler.received)
              .count();
      out.receive_to_send_cpu = std::max(0.0, process_cpu_seconds() - handler.received_cpu);
      lcm.publish(out_channel, &out);
      ++answered;
      if (!r.usable) {
        std::fprintf(
            stderr,
            "concord_solver[%s]: tick %lld iteration %d: Ipopt returned %s (unusable iterate)\n",
            subsystem.c_str(), static_cast<long long>(msg.tick), msg.iteration,
            r.status_text.c_str());
        solver.reset();
      }
    }
    std::printf("concord_solver[%s]: answered %lld iterates, dropped %llu messages\n",
                subsystem.c_str(), static_cast<long long>(answered),
                static_cast<unsigned long long>(filter.total_dropped()));
    std::printf("concord_solver[%s]: %s\n", subsystem.c_str(), one_iteration.summary().c_str());
    const auto& kkt = solver.kkt_cache_stats();
    std::printf("concord_solver[%s]: %s\n", subsystem.c_str(), solver::kkt_summary(kkt).c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "concord_solver: %s\n", e.what());
    return 2;
  }
}
