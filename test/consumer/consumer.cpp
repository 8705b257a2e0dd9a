// A program built against concord's installed package (test/consumer/CMakeLists.txt): finds the
// data directory (CONCORD_DATA_DIR), reads the Aliengo config, builds its model (concord::rbd) and
// its whole-body OCP (concord::ocp), solves the standing problem and evaluates the OCP at the
// solution, translates a robot state into its LCM message (concord::messages, concord::lcmtypes),
// and says whose Ipopt timers it runs and whether Ipopt's algorithm headers are on its include
// path. test_install_consumer.sh checks every line.
#include <IpUtils.hpp>
#include <cmath>
#include <concord/robot_state_t.hpp>
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "common/config/config.hpp"
#include "common/messages/translate.hpp"
#include "common/paths/data_dir.hpp"
#include "common/rbd/algorithms.hpp"
#include "common/rbd/model.hpp"
#include "solver/ipopt_solver.hpp"
#include "solver/ocp.hpp"

using namespace concord;

int main() try {
  std::printf("data_dir %s\n", paths::data_dir().c_str());
  const config::Config cfg = config::load(paths::config_dir() + "/aliengo.yaml");

  // The model, standing with its trunk at 0.3748 m: the feet's sphere centres at their radius.
  const rbd::Model model = rbd::build_model(cfg.robot.urdf);
  rbd::Data data(model);
  Eigen::VectorXd q = model.neutral();
  q[2] = 0.3748;
  const std::vector<std::string> joints = model.joint_names();
  for (std::size_t j = 0; j < joints.size(); ++j) q[7 + j] = cfg.robot.nominal_joints.at(joints[j]);
  const Eigen::VectorXd v = Eigen::VectorXd::Zero(model.nv);
  rbd::forward_kinematics(model, data, q);
  rbd::Matrix3 R;
  rbd::Vector3 p;
  rbd::frame_placement(model, data, model.frame_id(cfg.robot.feet[0]), R, p);
  const Eigen::VectorXd& tau = rbd::rnea(model, data, q, v, Eigen::VectorXd::Zero(model.nv));
  std::printf("model nq %d nv %d mass %.3f foot_z %.4f gravity_fz %.2f\n", model.nq, model.nv,
              model.total_mass(), p.z(), tau[2]);

  // The whole-body OCP on the standing problem, solved to tolerance, evaluated at its solution.
  solver::OcpProblem problem(cfg, "whole");
  problem.set_initial_state(q, v);
  std::vector<solver::StageReference> ref(problem.num_stages() + 1);
  for (auto& r : ref) {
    r.base_position = rbd::Vector3(0, 0, 0.375);
    r.contact.assign(cfg.robot.feet.size(), true);
    r.foot_position.assign(cfg.robot.feet.size(), rbd::Vector3(0, 0, cfg.robot.foot_radius));
    r.nominal_force = model.total_mass() * 9.81 / 4;
    const auto& ee = cfg.robot.end_effector_target;
    r.end_effector_position = rbd::Vector3(ee[0], ee[1], ee[2]);
  }
  problem.set_reference(ref);
  solver::SolverOptions options;
  options.max_iterations = 200;
  solver::SubsystemSolver ipopt(problem, options);
  const solver::SolveResult result = ipopt.solve();
  problem.evaluate(ipopt.x().data());
  double fz = 0;
  for (int i = 0; i < problem.num_feet(); ++i) fz += ipopt.x()[problem.idx_lambda(0) + 3 * i + 2];
  std::printf("ocp stages %d variables %d constraints %d status %d dynamics %.1e fz %.2f\n",
              problem.num_stages(), problem.num_variables(), problem.num_constraints(),
              result.status, problem.max_dynamics_residual(), fz);

  control::RobotState state;
  state.q = q;
  state.v = v;
  state.tau = Eigen::VectorXd::Zero(model.num_joints());
  state.contact.assign(cfg.robot.feet.size(), true);
  concord::robot_state_t msg;
  messages::to_message(state, 7, msg);
  std::printf("robot_state_t tick %lld joints %d bytes %d\n", static_cast<long long>(msg.tick),
              static_cast<int>(msg.num_joints), msg.getEncodedSize());

  // Ipopt's own timers (getrusage): the package's concord::ocp leaves them to Ipopt.
  std::printf("ipopt_timers %s cpu_time_positive %d\n",
              solver::ipopt_timers_free() ? "concord" : "ipopt", Ipopt::CpuTime() > 0 ? 1 : 0);
#if __has_include(<IpIpoptAlg.hpp>)
  std::printf("ipopt_algorithm_headers visible\n");
#else
  std::printf("ipopt_algorithm_headers hidden\n");
#endif
  return 0;
} catch (const std::exception& e) {
  std::fprintf(stderr, "concord_consumer: %s\n", e.what());
  return 1;
}
