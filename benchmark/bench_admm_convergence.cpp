// ADMM convergence alone, on fixed problems (issue 31, point 1): no plant, no messages; the
// coordinator's Admm and every subsystem's SolverCore (the classes the in-process controller runs),
// one warm-started Ipopt iteration per subsystem and ADMM iteration, as in the closed loop. Per
// case (four feet, two feet, the bound's flight phase, the arm robot) and start (cold; after a push
// on the measured state; after a command step, both from the converged cold run), it prints the
// iterations to a residual of 1e-3 and 1e-6 in fixed physical units, whatever the penalties, and
// the stitched first-stage torques' distance to the centralized optimum at the same barrier
// parameter. Run: build/benchmark/bench_admm_convergence [--case NAME] [--max-iterations N]
// (docs/benchmarks.md; --help lists the options).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/cli/cli.hpp"
#include "common/config/scenario.hpp"
#include "common/rbd/algorithms.hpp"
#include "coordinator/admm.hpp"
#include "coordinator/gait.hpp"
#include "solver/solver_core.hpp"

namespace {
using namespace concord;
using control::AdmmIterate;
using control::StageReference;
using control::SubsystemSolution;
using control::Vector6;
using Eigen::VectorXd;

/// A fixed problem: the whole robot's measured state and the references of every stage.
struct Problem {
  VectorXd q, v;
  std::vector<StageReference> ref;
};

struct Case {
  std::string name, scenario, what;
  /// The problem of the case, built on the scenario's whole-robot model.
  Problem (*make)(const config::Config&, const rbd::Model&);
};

double gravity_force(const rbd::Model& m) { return -m.gravity[2] * m.total_mass(); }

/// The nominal standing state (trunk at 0.3748 m, the config's nominal joints, at rest) and
/// standing references (test/solver/ocp_fixtures.hpp's standing_state and standing_reference),
/// the front feet in the air at stages [0, front_swing_to), their targets 5 cm above where they
/// stand (the fixture's targets lie under the trunk's centre: fine for stance feet, which have
/// none, not for a swing).
Problem standing(const config::Config& cfg, const rbd::Model& m, int front_swing_to) {
  Problem p;
  p.q = m.neutral();
  p.q[2] = 0.3748;
  const auto names = m.joint_names();
  for (std::size_t j = 0; j < names.size(); ++j) p.q[7 + j] = cfg.robot.nominal_joints.at(names[j]);
  p.v = VectorXd::Zero(m.nv);
  rbd::Data data(m);
  rbd::forward_kinematics(m, data, p.q);
  const auto& feet = cfg.robot.feet;
  const int N = static_cast<int>(cfg.ocp.stage_dt.size());
  p.ref.resize(N + 1);
  for (int k = 0; k <= N; ++k) {
    StageReference& r = p.ref[k];
    r.base_position = Eigen::Vector3d(0, 0, 0.375);
    r.contact.assign(feet.size(), true);
    for (std::size_t f = 0; f < feet.size(); ++f) {
      Eigen::Matrix3d Rf;
      Eigen::Vector3d pf;
      rbd::frame_placement(m, data, m.frame_id(feet[f]), Rf, pf);
      pf.z() = cfg.robot.foot_radius;
      const bool front = feet[f] == "FL_foot" || feet[f] == "FR_foot";
      if (front && k < front_swing_to) {
        r.contact[f] = false;
        pf.z() += 0.05;
      }
      r.foot_position.push_back(pf);
    }
    const int stance = static_cast<int>(std::count(r.contact.begin(), r.contact.end(), true));
    r.nominal_force = gravity_force(m) / std::max(1, stance);
    const auto& ee = cfg.robot.end_effector_target;
    r.end_effector_position = Eigen::Vector3d(ee[0], ee[1], ee[2]);
  }
  return p;
}

Problem four_feet(const config::Config& cfg, const rbd::Model& m) { return standing(cfg, m, 0); }

/// The bound in place (the scenario's gait, no velocity command), from the standing state, with
/// the references the coordinator's ReferenceGenerator makes kFlightAge after the front pair left
/// the floor (the gait started at 0 s): the front pair in the air at stage 0 (its touchdown 50 ms
/// on), the hind pair on the ground (its own swing from 0.16 s on). Earlier in the swing the
/// centralized Ipopt itself does not converge on this problem from rest (it cycles: 1000
/// iterations at 0, 0.05, 0.1, 0.125 and 0.15 s after lift-off), so there is no optimum to
/// compare with.
constexpr double kFlightAge = 0.2;

Problem bound_flight(const config::Config& cfg, const rbd::Model& m) {
  Problem p = standing(cfg, m, 0);
  coordinator::ReferenceGenerator gen(cfg, m);
  gen.scheduler().start(0.0);
  const auto& feet = cfg.robot.feet;
  for (double t = 0; t < 2.0; t += 0.005) {
    p.ref = gen.make(t, p.q, p.v);
    bool lift_off = true;
    for (std::size_t f = 0; f < feet.size(); ++f) {
      const bool front = feet[f] == "FL_foot" || feet[f] == "FR_foot";
      lift_off = lift_off && p.ref[0].contact[f] != front;
    }
    if (!lift_off) continue;
    p.ref = gen.make(t + kFlightAge, p.q, p.v);
    return p;
  }
  throw std::runtime_error(
      "bench_admm_convergence: the gait has no flight phase of the front pair");
}

/// The stance of test_admm_equivalence's AdmmEquivalenceOnTwoFeet (quadruped_two_foot_stand's, as
/// a centralized launched run holds it): trunk pitched 40 degrees nose-up, only the hind feet
/// down, the front feet held where they are, at rest.
Problem two_feet(const config::Config& cfg, const rbd::Model& m) {
  Problem p;
  const Eigen::Quaterniond R(Eigen::AngleAxisd(-0.703, Eigen::Vector3d::UnitY()));
  p.q = m.neutral();
  p.q.head<7>() << -0.265, 0, 0.495, R.w(), R.x(), R.y(), R.z();
  p.q.tail(12) << 0.003, 0.782, -1.598, 0.004, 0.783, -1.601, 0.010, 0.900, -1.486, -0.001, 0.900,
      -1.489;
  p.v = VectorXd::Zero(m.nv);
  rbd::Data data(m);
  rbd::forward_kinematics(m, data, p.q);
  const auto& feet = cfg.robot.feet;
  p.ref.resize(cfg.ocp.stage_dt.size() + 1);
  for (StageReference& r : p.ref) {
    r.base_position = p.q.head<3>();
    r.base_orientation = R;
    for (const auto& foot : feet) {
      Eigen::Matrix3d Rf;
      Eigen::Vector3d pf;
      rbd::frame_placement(m, data, m.frame_id(foot), Rf, pf);
      r.foot_position.push_back(pf);
      r.contact.push_back(foot == "RL_foot" || foot == "RR_foot");
    }
    r.nominal_force = gravity_force(m) / 2;
  }
  return p;
}

const std::vector<Case>& cases() {
  static const std::vector<Case> c = {
      {"four_feet", "quadruped_trot_distributed",
       "quadruped, front/hind, standing on four feet (the trot's stance)", four_feet},
      {"two_feet", "quadruped_two_foot_stand_distributed",
       "quadruped, front/hind, the 40-degree stance on the hind feet", two_feet},
      {"bound_flight", "quadruped_bound_distributed",
       "quadruped, front/hind, the bound's front pair in the air", bound_flight},
      {"arm", "arm_trot_distributed", "quadruped with arm, front/hind/arm, standing", four_feet},
      {"four_legs", "quadruped_trot_four_legs_distributed",
       "quadruped split per leg, standing on four feet", four_feet},
  };
  return c;
}

/// The disturbances, each applied to the converged cold run's last iterate: a push (+0.3 m/s
/// lateral base velocity in the measured state) and a command step (forward velocity reference 0 ->
/// 0.3 m/s, the base position reference moving with it, the consensus shifted by the reference's
/// change as the coordinator does, shift_consensus_with_reference).
constexpr double kPush = 0.3, kStep = 0.3;

Problem pushed(Problem p) {
  p.v[1] += kPush;  // base frame; the stances have no roll or yaw, so this is world lateral too
  return p;
}

Problem stepped(Problem p, const std::vector<double>& dt) {
  double t = 0;
  for (std::size_t k = 0; k < p.ref.size(); ++k) {
    StageReference& r = p.ref[k];
    const Eigen::Vector3d world(kStep, 0, 0);
    r.base_position += t * world;
    r.base_linear_velocity = r.base_orientation.conjugate() * world;
    if (k < dt.size()) t += dt[k];
  }
  return p;
}

/// The residual of one ADMM iteration in physical units: the twist disagreement
/// sqrt(sum_k sum_i ||v_ik - mean_i v_ik||^2) over stages 1..N (linear m/s, angular rad/s, no
/// weight), and the impulse balance sqrt(sum_k ||sum_i F_ik dt_k||^2) over stages 0..N-1 (force
/// N s, torque N m s).
struct Residual {
  double linear = 0, angular = 0, impulse = 0, angular_impulse = 0;
  double max() const { return std::max({linear, angular, impulse, angular_impulse}); }
};

Residual residual(const std::vector<SubsystemSolution>& a, const std::vector<double>& dt) {
  const int n = static_cast<int>(a.size()), N = static_cast<int>(dt.size());
  double l2 = 0, w2 = 0, f2 = 0, m2 = 0;
  for (int k = 1; k <= N; ++k) {
    Vector6 mean = Vector6::Zero();
    for (int i = 0; i < n; ++i) mean += a[i].base_twist[k];
    mean /= n;
    for (int i = 0; i < n; ++i) {
      const Vector6 d = a[i].base_twist[k] - mean;
      l2 += d.head<3>().squaredNorm();
      w2 += d.tail<3>().squaredNorm();
    }
  }
  for (int k = 0; k < N; ++k) {
    Vector6 sum = Vector6::Zero();
    for (int i = 0; i < n; ++i) sum += a[i].wrench[k];
    f2 += (sum.head<3>() * dt[k]).squaredNorm();
    m2 += (sum.tail<3>() * dt[k]).squaredNorm();
  }
  return {std::sqrt(l2), std::sqrt(w2), std::sqrt(f2), std::sqrt(m2)};
}

/// The scenario's distributed controller on fixed problems: its Admm and one SolverCore per
/// subsystem, driven like Coordinator::fill_iterates / update_admm with one Ipopt iteration per
/// call (the cold start too), without the stopping test.
class Distributed {
 public:
  Distributed(const config::Scenario& sc, int ipopt_iterations)
      : sc_(sc),
        ipopt_iterations_(ipopt_iterations),
        admm_(sc.admm, sc.solvers, sc.config.ocp.stage_dt) {
    for (const auto& name : sc.solvers)
      solvers_.push_back(std::make_unique<solver::SolverCore>(sc.config, name));
    answers_.resize(solvers_.size());
  }
  /// A new tick on problem p, warm (solvers, z, duals and wrench targets kept); with `before`,
  /// z moves by the change of the twist references since it (Coordinator::shift_consensus).
  void start(const Problem& p, const Problem* before = nullptr) {
    ++tick_;
    iteration_ = 0;
    problem_ = p;
    if (before && sc_.admm.shift_consensus_with_reference) {
      for (std::size_t k = 1; k < p.ref.size(); ++k) {
        Vector6 d;
        d << p.ref[k].base_linear_velocity - before->ref[k].base_linear_velocity,
            p.ref[k].base_angular_velocity - before->ref[k].base_angular_velocity;
        admm_.shift_z(static_cast<int>(k), d);
      }
    }
  }
  /// One ADMM iteration: every subsystem's call, then the coordinator's update.
  Residual iterate() {
    for (std::size_t i = 0; i < solvers_.size(); ++i) {
      AdmmIterate it;
      it.tick = tick_;
      it.iteration = iteration_;
      it.subsystem = sc_.solvers[i];
      it.q = problem_.q;
      it.v = problem_.v;
      it.reference = problem_.ref;
      it.max_ipopt_iterations = it.cold_ipopt_iterations = ipopt_iterations_;
      control::AdmmInputs& a = it.admm;
      a.sigma = sc_.admm.sigma;
      for (int d = 0; d < 6; ++d) a.twist_weight[d] = sc_.admm.twist_weight[d];
      admm_.inputs(static_cast<int>(i), a);
      answers_[i] = solvers_[i]->solve(it);
      if (!answers_[i].usable) ++unusable_;
    }
    admm_.update(answers_);
    ++iteration_;
    return residual(answers_, sc_.config.ocp.stage_dt);
  }
  /// The stitched first-stage torques of the last answers.
  VectorXd torques(int nj) const {
    VectorXd tau = VectorXd::Zero(nj);
    for (const auto& a : answers_) {
      for (std::size_t j = 0; j < a.joint_index.size(); ++j) tau[a.joint_index[j]] = a.tau[j];
    }
    return tau;
  }
  int unusable() const { return unusable_; }

 private:
  const config::Scenario& sc_;
  int ipopt_iterations_;
  coordinator::Admm admm_;
  std::vector<std::unique_ptr<solver::SolverCore>> solvers_;
  std::vector<SubsystemSolution> answers_;
  Problem problem_;
  std::int64_t tick_ = -1;
  int iteration_ = 0, unusable_ = 0;
};

struct Centralized {
  VectorXd tau;
  bool solved = false;  ///< Ipopt converged (else tau is no optimum)
  int iterations = 0;   ///< of the solve to tolerance
};

/// The centralized optimum's first-stage torques at the barrier parameter that one-iteration calls
/// keep (every call starts from mu_init: docs/ocp.md): solved to tolerance (at most 1000 Ipopt
/// iterations), then 50 one-iteration calls, as test_admm_equivalence does.
Centralized centralized(const config::Config& cfg, const Problem& p) {
  solver::SolverCore whole(cfg, "whole");
  AdmmIterate it;
  it.subsystem = "whole";
  it.q = p.q;
  it.v = p.v;
  it.reference = p.ref;
  it.max_ipopt_iterations = it.cold_ipopt_iterations = 1000;
  const SubsystemSolution* a = &whole.solve(it);
  Centralized c;
  c.solved = a->status == 0 || a->status == 1;  // Solve_Succeeded, Solved_To_Acceptable_Level
  c.iterations = a->ipopt_iterations;
  it.max_ipopt_iterations = it.cold_ipopt_iterations = 1;
  for (int i = 0; i < 50; ++i) {
    ++it.iteration;
    a = &whole.solve(it);
  }
  c.tau = a->tau;  // the whole robot's joints in order
  return c;
}

/// One start's record: the residual after every iteration, the torques' distance at the end.
struct Run {
  std::string start;
  std::vector<Residual> residual;
  double tau_relative = 0, tau_max_abs = 0;
  bool central_solved = false;  ///< the centralized reference converged
  int central_iterations = 0;
  double seconds = 0;
};

/// The first iteration (1-based) from which the residual stays at or below threshold up to the
/// cap; 0 when the last one is above.
int iterations_to(const std::vector<Residual>& r, double threshold) {
  int n = static_cast<int>(r.size());
  if (n == 0 || r.back().max() > threshold) return 0;
  while (n > 1 && r[n - 2].max() <= threshold) --n;
  return n;
}

std::string iterations_text(const Run& run, double threshold) {
  const int n = iterations_to(run.residual, threshold);
  char buf[64];
  if (n > 0) {
    std::snprintf(buf, sizeof buf, "%d", n);
  } else {
    std::snprintf(buf, sizeof buf, "not in %zu (%.1e)", run.residual.size(),
                  run.residual.empty() ? 0.0 : run.residual.back().max());
  }
  return buf;
}

Run run_from(Distributed& d, const Problem& p, const Problem* before, const std::string& start,
             int max_iterations, const Centralized& c) {
  const auto t0 = std::chrono::steady_clock::now();
  Run run;
  run.start = start;
  d.start(p, before);
  for (int n = 0; n < max_iterations; ++n) run.residual.push_back(d.iterate());
  const VectorXd tau = d.torques(static_cast<int>(c.tau.size()));
  run.tau_relative = (tau - c.tau).norm() / c.tau.norm();
  run.tau_max_abs = (tau - c.tau).cwiseAbs().maxCoeff();
  run.central_solved = c.solved;
  run.central_iterations = c.iterations;
  run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return run;
}

void print_run(const std::string& name, const Run& r) {
  const Residual& e = r.residual.back();
  char central[32];
  if (r.central_solved) {
    std::snprintf(central, sizeof central, "%d", r.central_iterations);
  } else {
    std::snprintf(central, sizeof central, "not in %d", r.central_iterations);
  }
  std::printf("%-13s %-5s %-20s %-20s %8.1e %8.1e %8.1e %8.1e %9.3f %% %8.4f%s  %s\n", name.c_str(),
              r.start.c_str(), iterations_text(r, 1e-3).c_str(), iterations_text(r, 1e-6).c_str(),
              e.linear, e.angular, e.impulse, e.angular_impulse, 100 * r.tau_relative,
              r.tau_max_abs, r.central_solved ? " " : "*", central);
}

}  // namespace

int main(int argc, char** argv) {
  std::string only;
  int max_iterations = 400;
  bool equal_weights = false;
  int ipopt_iterations = 1;
  double rho = 0, wrench_weight = 0;
  std::string subsystem_weights;
  double angular_twist_weight = 0;
  std::string sharing_dual;
  std::vector<std::string> names;
  for (const Case& c : cases()) names.push_back(c.name);
  cli::Parser parser(
      "bench_admm_convergence", "[options]",
      "ADMM convergence alone on fixed problems (no plant): per case, from cold and from the\n"
      "converged solution after a push (+0.3 m/s lateral base velocity) and after a command step\n"
      "(forward velocity reference 0 -> 0.3 m/s), with one warm-started Ipopt iteration per\n"
      "subsystem and ADMM iteration and the ADMM settings of the case's distributed scenario. It\n"
      "prints the iterations until the residual stays at or below 1e-3 and 1e-6 (the largest of:\n"
      "twist disagreement m/s and rad/s, impulse balance N s and N m s, unweighted), the final\n"
      "residuals, and the stitched first-stage torques' distance to the centralized optimum at\n"
      "the same barrier parameter (docs/benchmarks.md).");
  parser.choice("--case", only, names, "one case only (default: all)")
      .option("--max-iterations", max_iterations, "N", "ADMM iterations per start (default 400)")
      .flag("--equal-wrench-weights", equal_weights,
            "every subsystem with the scenario's wrench_weight (no\nsubsystem_wrench_weight)")
      .option("--ipopt-iterations", ipopt_iterations, "N",
              "Ipopt iterations per subsystem and ADMM iteration (default 1, as\nin the closed "
              "loop; more: ADMM with nearly exact subsystem solves)")
      .option("--rho", rho, "RHO", "the twist consensus penalty (default: the scenario's)")
      .option("--wrench-weight", wrench_weight, "RHO_F",
              "rho_F of every subsystem (default: the scenario's)")
      .option("--angular-twist-weight", angular_twist_weight, "W",
              "the twist consensus weight of the angular components (default:\nthe scenario's)")
      .option("--subsystem-wrench-weights", subsystem_weights, "NAME=W,...",
              "rho_F of the subsystems named (after --wrench-weight)")
      .choice("--sharing-dual", sharing_dual, config::kSharingDualNames.names(),
              "the sharing dual (default: the scenario's; docs/admm.md)");
  int code = 0;
  if (!cli::parse_or_exit(parser, argc, argv, code)) return code;
  if (max_iterations < 1 || ipopt_iterations < 1) {
    std::fprintf(stderr,
                 "bench_admm_convergence: --max-iterations and --ipopt-iterations: at least 1\n");
    return 2;
  }
  std::vector<std::pair<std::string, Run>> table;
  int unusable = 0;
  for (const Case& c : cases()) {
    if (!only.empty() && c.name != only) continue;
    const auto t0 = std::chrono::steady_clock::now();
    config::Scenario sc = config::load_scenario(
        config::scenario_file(c.scenario, std::string(CONCORD_CONFIG_DIR) + "/scenarios"));
    if (equal_weights) sc.admm.subsystem_wrench_weight.clear();
    if (rho > 0) sc.admm.rho = rho;
    if (!sharing_dual.empty())
      sc.admm.sharing_dual = *config::kSharingDualNames.parse(sharing_dual);
    if (angular_twist_weight > 0) {
      for (int d = 3; d < 6; ++d) sc.admm.twist_weight[d] = angular_twist_weight;
    }
    if (wrench_weight > 0) {
      sc.admm.wrench_weight = wrench_weight;
      sc.admm.subsystem_wrench_weight.clear();
    }
    for (std::size_t at = 0; at < subsystem_weights.size();) {
      std::size_t end = subsystem_weights.find(',', at);
      if (end == std::string::npos) end = subsystem_weights.size();
      const std::string item = subsystem_weights.substr(at, end - at);
      const std::size_t eq = item.find('=');
      char* rest = nullptr;
      const double w = eq == std::string::npos ? 0 : std::strtod(item.c_str() + eq + 1, &rest);
      if (eq == std::string::npos || rest == item.c_str() + eq + 1 || *rest != '\0' || !(w > 0)) {
        std::fprintf(stderr,
                     "bench_admm_convergence: --subsystem-wrench-weights %s: NAME=W, W > 0\n",
                     item.c_str());
        return 2;
      }
      sc.admm.subsystem_wrench_weight[item.substr(0, eq)] = w;
      at = end + 1;
    }
    const rbd::Model model =
        rbd::build_model(sc.config.robot.urdf, {{}, 1.0, sc.config.robot.feet});
    const Problem p0 = c.make(sc.config, model);
    const Problem p_push = pushed(p0);
    const Problem p_step = stepped(p0, sc.config.ocp.stage_dt);
    std::printf("%s: %s; scenario %s (rho %g, rho_F %g", c.name.c_str(), c.what.c_str(),
                c.scenario.c_str(), sc.admm.rho, sc.admm.wrench_weight);
    for (const auto& s : sc.solvers) {
      if (sc.admm.wrench_weight_of(s) != sc.admm.wrench_weight)
        std::printf(", %s %g", s.c_str(), sc.admm.wrench_weight_of(s));
    }
    std::printf(")\n");
    const Centralized c_0 = centralized(sc.config, p0), c_push = centralized(sc.config, p_push),
                      c_step = centralized(sc.config, p_step);
    // Two runs of the same cold start (the solvers cannot be copied): one goes on to the push,
    // the other to the command step.
    Distributed a(sc, ipopt_iterations), b(sc, ipopt_iterations);
    const Run cold = run_from(a, p0, nullptr, "cold", max_iterations, c_0);
    const Run push = run_from(a, p_push, nullptr, "push", max_iterations, c_push);
    run_from(b, p0, nullptr, "cold", max_iterations, c_0);
    const Run step = run_from(b, p_step, &p0, "step", max_iterations, c_step);
    unusable += a.unusable() + b.unusable();
    for (const Run* r : {&cold, &push, &step}) table.emplace_back(c.name, *r);
    std::fflush(stdout);
    std::fprintf(stderr,
                 "bench_admm_convergence: %s done in %.1f s: to 1e-3 cold %s, push %s, step %s; "
                 "to 1e-6 cold %s\n",
                 c.name.c_str(),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                 iterations_text(cold, 1e-3).c_str(), iterations_text(push, 1e-3).c_str(),
                 iterations_text(step, 1e-3).c_str(), iterations_text(cold, 1e-6).c_str());
    for (std::size_t n = 1; n <= cold.residual.size();
         n = n < 10 ? n + 1 : n + std::max<std::size_t>(10, cold.residual.size() / 10)) {
      const Residual& r = cold.residual[n - 1];
      std::printf("  cold iteration %4zu: twist %.2e m/s %.2e rad/s, impulse %.2e N s %.2e N m s\n",
                  n, r.linear, r.angular, r.impulse, r.angular_impulse);
    }
  }
  std::printf(
      "\nADMM iterations until the residual stays <= 1e-3 and <= 1e-6 (cap %d; \"not in N (r)\": "
      "the\nresidual r after the cap); final residuals; stitched first-stage torques against "
      "the centralized optimum\n",
      max_iterations);
  std::printf("%-13s %-5s %-20s %-20s %8s %8s %8s %8s %11s %8s   %s\n", "case", "start", "to 1e-3",
              "to 1e-6", "m/s", "rad/s", "N s", "N m s", "tau rel", "max N m", "centralized");
  for (const auto& [name, run] : table) print_run(name, run);
  std::printf(
      "centralized: Ipopt iterations of its solve to tolerance; * and \"not in\": it did not "
      "converge, the\ntorque distance is to no optimum\n");
  if (unusable > 0) std::printf("%d solver calls were unusable\n", unusable);
  return 0;
}
