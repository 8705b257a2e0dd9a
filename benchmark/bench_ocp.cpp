// Ipopt on the subsystem OCP: per-call time of a warm-started one-iteration call (one MPC tick)
// split into our evaluation and the rest (Ipopt's per-call work, MUMPS), and a full solve from
// cold, for the whole quadruped and its front half at the default horizon. The variants (Ipopt
// call x contact encoding x linear solver) run interleaved, call by call, each on its own copy of
// the problem, so that all see the same machine load; the lean call is compared with the stock
// ReOptimizeTNLP call of the same problem (same encoding and linear solver).
// Run: build/benchmark/bench_ocp [--calls N] [--threads T] [--only quadruped/front]
//      [--ipopt-call lean|stock]... [--contact-encoding constant|bounds]...
//      [--linear-solver riccati|mumps-cached|mumps]... [--ipopt NAME VALUE]... [--evict-cache MB]
//      [--value-only-trials] (docs/benchmarks.md; --help lists the options)
// --evict-cache writes MB megabytes of other memory before every call: the caches a solver
// process finds after the simulator, coordinator, logger and other solvers ran in between.
#include <algorithm>
#include <cstdio>
#include <string>
#include <memory>
#include <stdexcept>
#include <vector>

#include "common/cli/cli.hpp"
#include "common/config/config.hpp"
#include "coordinator/admm.hpp"
#include "solver/solver_core.hpp"
#include "solver/ipopt_solver.hpp"

namespace {
using namespace concord;
using solver::VectorX;

double percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5))];
}

void standing(solver::OcpProblem& p) {
  const double mass = rbd::build_model(p.config().robot.urdf).total_mass();
  VectorX q = p.model().neutral(), v = VectorX::Zero(p.model().nv);
  q[2] = 0.3748;
  const auto names = p.model().joint_names();
  for (std::size_t j = 0; j < names.size(); ++j)
    q[7 + j] = p.config().robot.nominal_joints.at(names[j]);
  p.set_initial_state(q, v);
  std::vector<control::StageReference> ref(p.num_stages() + 1);
  const auto& feet = p.config().robot.feet;
  for (int k = 0; k <= p.num_stages(); ++k) {
    ref[k].base_position = {0, 0, 0.375};
    ref[k].base_linear_velocity = {0.3, 0, 0};
    ref[k].contact.assign(feet.size(), true);
    ref[k].foot_position.assign(feet.size(), {0, 0, 0.0265});
    // A trot-like pattern: the FL/RR pair swings over the middle of the horizon.
    if (k >= 3 && k < 9) {
      ref[k].contact[0] = ref[k].contact[3] = false;
      ref[k].foot_position[0].z() = ref[k].foot_position[3].z() = 0.08;
    }
    int n = 0;
    for (bool c : ref[k].contact) n += c;
    ref[k].nominal_force = mass * 9.81 / n;
  }
  p.set_reference(ref);
}

std::vector<std::pair<std::string, std::string>> g_extra;
bool g_value_only_trials = false;
std::vector<char> g_evict;  // --evict-cache: written before every call of the interleaved loop

void evict_caches() {
  static char round = 0;
  ++round;
  for (std::size_t i = 0; i < g_evict.size(); i += 64) g_evict[i] = round;
}
std::vector<std::string> g_linear_solvers = {"riccati"};
std::vector<std::string> g_calls = {"lean", "stock"};
std::vector<std::string> g_encodings = {"constant", "bounds"};

struct Variant {
  std::string call, encoding, linear_solver;
  std::string name() const { return call + "/" + encoding + "/" + linear_solver; }
};

/// The cross product of the calls, encodings and linear solvers asked for, without the
/// combinations that do not exist (the lean call needs the constant encoding and a KKT solve of
/// kkt_factor_cache.hpp).
std::vector<Variant> variants() {
  std::vector<Variant> out;
  for (const auto& c : g_calls) {
    for (const auto& e : g_encodings) {
      for (const auto& ls : g_linear_solvers) {
        const std::string base = ls.substr(0, ls.find(':'));
        if (c == "lean" && (e != "constant" || base == "mumps" || !solver::lean_ipopt_available()))
          continue;
        out.push_back({c, e, ls});
      }
    }
  }
  return out;
}

/// "mumps-cached" or "mumps", optionally followed by MUMPS ICNTL settings: "mumps-cached:6=5,7=6".
void set_linear_solver(const std::string& spec, solver::SolverOptions& o) {
  const std::size_t colon = spec.find(':');
  o.linear_solver = spec.substr(0, colon);
  if (colon == std::string::npos) return;
  std::string rest = spec.substr(colon + 1);
  for (std::size_t pos = 0; pos < rest.size();) {
    std::size_t end = rest.find(',', pos);
    if (end == std::string::npos) end = rest.size();
    const std::string item = rest.substr(pos, end - pos);
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) throw std::runtime_error("bad ICNTL setting '" + item + "'");
    o.mumps_icntl.emplace_back(std::stoi(item.substr(0, eq)), std::stoi(item.substr(eq + 1)));
    pos = end + 1;
  }
}

/// The interface wrench of a half at the centralized solution of the same problem (exact: see
/// test_split_exactness), so that the half's problem has the centralized motion as its solution.
void set_centralized_wrench(const config::Config& cfg, solver::OcpProblem& p) {
  solver::OcpProblem whole(cfg, "whole");
  standing(whole);
  solver::SolverOptions o;
  o.max_iterations = 300;
  solver::SubsystemSolver s(whole, o);
  s.solve();
  std::vector<coordinator::SubsystemSolution> answers;
  std::vector<std::string> halves;
  int self = -1;
  for (const auto& sub : cfg.subsystems) {
    if (sub.name == "whole") continue;
    const std::string half = sub.name;
    halves.push_back(half);
    if (p.subsystem().name == half) self = static_cast<int>(answers.size());
    solver::OcpProblem h(cfg, half);
    standing(h);
    const VectorX x = solver::restrict_from(h, whole, s.x(), {});
    h.evaluate(x.data());
    answers.emplace_back();
    solver::solution_terms(h, x, answers.back());
    answers.back().usable = true;
  }
  config::AdmmConfig ac;
  ac.rho = 1;
  coordinator::Admm admm(ac, halves, cfg.ocp.stage_dt);
  admm.update(answers);
  solver::AdmmTerms& terms = solver::add_admm_terms(p);
  for (int k = 0; k < p.num_stages(); ++k) terms.wrench[k] = admm.wrench(self, k);
}

void run(const config::Config& cfg, const std::string& name, int calls, int threads) {
  solver::OcpProblem p(cfg, name, threads);
  standing(p);
  if (name != "whole") set_centralized_wrench(cfg, p);
  std::printf(
      "\n%s: %d stages, %d variables per stage (x %d + u %d), n = %d, m = %d, nnz(J) = %d, nnz(H) "
      "= %d\n",
      name.c_str(), p.num_stages(), p.stage_size(), p.model().nv + p.model().nq,
      p.stage_size() - p.model().nv - p.model().nq, p.num_variables(), p.num_constraints(),
      p.nnz_jacobian(), p.nnz_hessian());
  {
    solver::SolverOptions o;
    o.max_iterations = 300;
    o.extra = g_extra;
    std::vector<double> t;
    int iters = 0;
    for (int rep = 0; rep < 5; ++rep) {
      solver::SubsystemSolver s(p, o);
      const auto r = s.solve();
      t.push_back(r.wall_time);
      iters = r.iterations;
    }
    std::printf("  full solve from cold: median %.2f ms, %d iterations\n", 1e3 * percentile(t, 0.5),
                iters);
  }
  // The warm one-iteration calls of every variant, interleaved so that all see the same machine
  // load. Each variant has its own copy of the problem: the evaluation skips stages unchanged since
  // the problem's last evaluation, which must be its own solver's last point.
  const std::vector<Variant> solvers = variants();
  std::vector<std::unique_ptr<solver::OcpProblem>> problems;
  std::vector<std::unique_ptr<solver::SubsystemSolver>> s;
  for (const auto& variant : solvers) {
    problems.push_back(std::make_unique<solver::OcpProblem>(cfg, name, threads));
    solver::OcpProblem& copy = *problems.back();
    standing(copy);
    solver::add_admm_terms(copy) = solver::add_admm_terms(p);
    solver::SolverOptions rti;
    rti.extra = g_extra;
    rti.value_only_trials = g_value_only_trials;
    rti.ipopt_call = variant.call;
    rti.contact_encoding = variant.encoding;
    set_linear_solver(variant.linear_solver, rti);
    s.push_back(std::make_unique<solver::SubsystemSolver>(copy, rti));
  }
  std::vector<std::vector<double>> wall(solvers.size()), eval(solvers.size()),
      factor(solvers.size()), backsolve(solvers.size());
  std::vector<long> points(solvers.size(), 0);
  for (int i = 0; i < calls + 10; ++i) {
    for (std::size_t j = 0; j < solvers.size(); ++j) {
      const solver::KktFactorCacheStats before = s[j]->kkt_cache_stats();
      evict_caches();
      const auto r = s[j]->solve();
      if (i < 10) continue;  // the first calls converge from cold
      const solver::KktFactorCacheStats& after = s[j]->kkt_cache_stats();
      wall[j].push_back(r.wall_time);
      eval[j].push_back(r.eval_time);
      factor[j].push_back(after.factorize_seconds - before.factorize_seconds);
      backsolve[j].push_back(after.solve_seconds - before.solve_seconds);
      points[j] += r.evaluations;
    }
  }
  std::vector<double> own(solvers.size(), 0);
  for (std::size_t j = 0; j < solvers.size(); ++j) {
    const double w50 = percentile(wall[j], 0.5), e50 = percentile(eval[j], 0.5);
    std::printf("  one-iteration warm call, %s: median %.3f ms, p90 %.3f ms\n",
                solvers[j].name().c_str(), 1e3 * w50, 1e3 * percentile(wall[j], 0.9));
    std::printf(
        "    evaluation (model, derivatives, assembly): median %.3f ms (%.0f %%), %.2f points "
        "per call\n",
        1e3 * e50, 100 * e50 / w50, static_cast<double>(points[j]) / calls);
    const auto& st = s[j]->kkt_cache_stats();
    if (st.factorizations == 0) {  // Ipopt's own MUMPS interface: not timed separately
      std::printf("    Ipopt and MUMPS (the rest): median %.3f ms\n", 1e3 * (w50 - e50));
      continue;
    }
    const double f50 = percentile(factor[j], 0.5), b50 = percentile(backsolve[j], 0.5);
    std::printf(
        "    KKT factorization: median %.3f ms (%.0f %%); back-solves: median %.3f ms "
        "(%.0f %%)\n",
        1e3 * f50, 100 * f50 / w50, 1e3 * b50, 100 * b50 / w50);
    own[j] = w50 - e50 - f50 - b50;
    std::printf("    Ipopt's own work (the rest): %.3f ms (%.0f %%)\n", 1e3 * own[j],
                100 * own[j] / w50);
    std::printf("    %s", solver::kkt_summary(st).c_str());
    if (st.last_flops > 0) {
      std::printf("; last MUMPS factorization %.2f Mflop, %ld factor entries, %ld delayed pivots",
                  1e-6 * st.last_flops, st.last_factor_entries, st.last_delayed_pivots);
    }
    std::printf("\n");
  }
  // The lean call against the stock call of the same problem (same encoding and linear solver):
  // the ratio of the medians, and of Ipopt's own work.
  for (std::size_t j = 0; j < solvers.size(); ++j) {
    if (solvers[j].call != "lean") continue;
    for (std::size_t i = 0; i < solvers.size(); ++i) {
      if (solvers[i].call != "stock" || solvers[i].encoding != solvers[j].encoding ||
          solvers[i].linear_solver != solvers[j].linear_solver)
        continue;
      const double lean = percentile(wall[j], 0.5), stock = percentile(wall[i], 0.5);
      std::printf("  lean / stock (%s/%s): call %.3f / %.3f ms = %.2f", solvers[j].encoding.c_str(),
                  solvers[j].linear_solver.c_str(), 1e3 * lean, 1e3 * stock, lean / stock);
      if (own[i] > 0) {
        std::printf("; Ipopt's own work %.3f / %.3f ms = %.2f", 1e3 * own[j], 1e3 * own[i],
                    own[j] / own[i]);
      }
      std::printf("\n");
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  int calls = 200, threads = 1;
  std::string only;  // --only ROBOT/SUBSYSTEM, e.g. quadruped/front (for profiling one problem)
  double evict_mb = 0;
  std::vector<std::string> linear_solvers, ipopt, calls_list, encodings;
  cli::Parser parser("bench_ocp", "[options]",
                     "One Ipopt call on the subsystem OCP: per-call time of warm-started "
                     "one-iteration calls and a\nfull solve from cold, per problem and linear "
                     "solver (docs/benchmarks.md).");
  parser.option("--calls", calls, "N", "warm calls per problem (default 200)")
      .option("--threads", threads, "T", "evaluation threads (default 1)")
      .option("--only", only, "ROBOT/SUBSYSTEM",
              "one problem only: quadruped/whole, quadruped/front, arm/whole,\narm/front or "
              "arm/arm")
      .list("--ipopt-call", calls_list, "CALL",
            "lean or stock (SolverOptions::ipopt_call); repeatable\n(default: both; lean only "
            "where built)")
      .list("--contact-encoding", encodings, "ENCODING",
            "constant or bounds (SolverOptions::contact_encoding);\nrepeatable (default: both)")
      .list("--linear-solver", linear_solvers, "SOLVER",
            "riccati, mumps-cached[:ICNTL=V,...] or mumps; repeatable\n(default: riccati)")
      .list("--ipopt", ipopt, "NAME VALUE", "an Ipopt option for every call; repeatable", 2)
      .option("--evict-cache", evict_mb, "MB",
              "write MB megabytes of other memory before every call, > 0 and <= 4096")
      .flag("--value-only-trials", g_value_only_trials,
            "evaluate values alone at Ipopt's line-search trial points\n"
            "(SolverOptions::value_only_trials)");
  int code = 0;
  if (!cli::parse_or_exit(parser, argc, argv, code)) return code;
  if (parser.given("--evict-cache")) {
    if (!(evict_mb > 0 && evict_mb <= 4096)) {
      std::fprintf(stderr, "bench_ocp: --evict-cache %g: a size in MB, > 0 and <= 4096\n",
                   evict_mb);
      return 2;
    }
    g_evict.assign(static_cast<std::size_t>(evict_mb * (1 << 20)), 0);
  }
  if (!linear_solvers.empty()) g_linear_solvers = linear_solvers;
  if (!calls_list.empty()) g_calls = calls_list;
  if (!encodings.empty()) g_encodings = encodings;
  if (variants().empty()) {
    std::fprintf(stderr,
                 "bench_ocp: no variant to run (the lean call needs the constant "
                 "encoding, a linear solver other than mumps and a build with it)\n");
    return 2;
  }
  for (std::size_t i = 0; i + 1 < ipopt.size(); i += 2)
    g_extra.emplace_back(ipopt[i], ipopt[i + 1]);
  const auto cfg = config::load(std::string(CONCORD_CONFIG_DIR) + "/aliengo.yaml");
  const auto arm = config::load(std::string(CONCORD_CONFIG_DIR) + "/aliengo_z1.yaml");
  std::printf(
      "bench_ocp: %d warm calls per problem, %d evaluation thread(s); Ipopt's CPU timers %s", calls,
      threads, solver::ipopt_timers_free() ? "free (ipopt_timers.cpp)" : "Ipopt's");
  if (!g_evict.empty()) {
    std::printf(", %.1f MB written before every call",
                static_cast<double>(g_evict.size()) / (1 << 20));
  }
  std::printf("\n");
  auto bench = [&](const config::Config& c, const std::string& robot, const std::string& sub) {
    if (only.empty() || only == robot + "/" + sub) run(c, sub, calls, threads);
  };
  bench(cfg, "quadruped", "whole");
  bench(cfg, "quadruped", "front");
  std::printf("\nthe quadruped with the Z1 arm (config/aliengo_z1.yaml):\n");
  bench(arm, "arm", "whole");
  bench(arm, "arm", "front");
  bench(arm, "arm", "arm");
  return 0;
}
