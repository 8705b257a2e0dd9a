// report_synthetic_log: writes an lcm-logger log of a made-up distributed run of the Aliengo with
// the Z1 arm (solvers front, hind and arm) whose end-of-horizon disagreement and end-effector error
// are known in closed form, for test_log_report_figures.sh.
//
//   report_synthetic_log LOG EXPECTED_CSV
//
// 200 ticks at 100 Hz (sim time 0 .. 1.99 s); the forward velocity reference is 0 (stand) before
// tick 100 and 0.3 m/s from it. Every tick has two ADMM iterations (ADMM_STATUS.iteration 2) and
// each solver answers both; the answers to iteration 0 disagree by about 1 m (they must not
// count), those to iteration 1 are
//   front  P,  hind  P + (a, 0, 0),  arm  P + (0, b, 0),   a = 1 mm (k mod 5), b = 0.5 mm (k mod 3)
// at the last of 3 stages (base_pose[2]), so the disagreement is sqrt(a^2 + b^2); except
//   tick 0    every answer 0.5 m apart (the cold start: left out of the statistics)
//   tick 50   the arm's answer is not usable: a
//   tick 60   one ADMM iteration only (ADMM_STATUS.iteration 1): its iteration-0 answers, 2 mm
//   tick 70   front answers iteration 1 twice, first 1 m off: the last answer counts
// The robot states put the arm at its nominal posture (models/aliengo_z1_nominal.yaml: ee at the
// target (0.45, 0, 0.30) m in the trunk frame) except arm_joint1 = theta: joint 1 turns about the
// trunk's vertical through (0.10, 0) m, 0.35 m from the target, so the error is 0.7 sin(theta / 2)
// whatever the base pose (here yawed, rolled and moving). theta = 0.4 rad while standing,
// 0.002 rad ((7 k) mod 13) after.
//
// Prints the expected figures ("horizon_median M", "horizon_p90 M", "horizon_count N",
// "ee_median M", "ee_p90 M", "ee_count N", "ee_from S"), numpy-style percentiles, and writes
// EXPECTED_CSV: tick,horizon_disagreement,ee_error per tick.

#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <map>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "concord/lcm/channels.hpp"
#include "analysis/log_reader.hpp"

namespace {

constexpr std::int64_t kRunId = 7;  // one run: the log reader keeps the first state's
constexpr int kTicks = 200;
constexpr int kStandTicks = 100;
constexpr int kStages = 3;
const char* const kSubsystems[3] = {"front", "hind", "arm"};

using Rows = std::vector<std::vector<double>>;
Rows rows(int n, int m, double value = 0.0) {
  return Rows(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(m), value));
}

class Writer {
 public:
  explicit Writer(const std::string& path) : log_(path, "w") {}
  bool good() const { return log_.good(); }
  template <class Msg>
  bool write(std::int64_t utime, const std::string& channel, Msg msg) {
    // Numbered per channel as a publisher does (the log reader drops what does not move on).
    msg.seq = next_seq_[channel]++;
    msg.run_id = kRunId;
    std::vector<std::uint8_t> bytes(static_cast<std::size_t>(msg.getEncodedSize()));
    if (msg.encode(bytes.data(), 0, static_cast<int>(bytes.size())) !=
        static_cast<int>(bytes.size())) {
      return false;
    }
    lcm::LogEvent event;
    event.eventnum = 0;
    event.timestamp = utime;
    event.channel = channel;
    event.datalen = static_cast<std::int32_t>(bytes.size());
    event.data = bytes.data();
    return log_.writeEvent(&event) == 0;
  }

 private:
  lcm::LogFile log_;
  std::map<std::string, std::int64_t> next_seq_;
};

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double pos = q / 100.0 * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(pos);
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

concord::subsystem_solution_t answer(int tick, int iteration, const std::string& subsystem,
                                     const double end[3], bool usable) {
  concord::subsystem_solution_t m{};
  m.tick = tick;
  m.iteration = iteration;
  m.subsystem = subsystem;
  m.usable = usable;
  m.ipopt_iterations = 1;
  m.solve_time = 1e-3;
  m.num_stages = kStages;
  m.base_twist = rows(kStages, 6);
  m.base_pose = rows(kStages, 7);
  for (int k = 0; k < kStages; ++k) {
    m.base_pose[static_cast<std::size_t>(k)][3] = 1.0;
    m.base_pose[static_cast<std::size_t>(k)][0] = 0.01 * k;  // earlier stages: anything
  }
  for (int i = 0; i < 3; ++i) m.base_pose[kStages - 1][static_cast<std::size_t>(i)] = end[i];
  m.free_twist = rows(kStages, 6);
  m.mobility = rows(kStages, 36);
  m.wrench = rows(kStages, 6);
  m.num_joints = 0;
  return m;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: report_synthetic_log LOG EXPECTED_CSV\n");
    return 2;
  }
  Writer w(argv[1]);
  std::FILE* csv = std::fopen(argv[2], "w");
  if (!w.good() || !csv) {
    std::fprintf(stderr, "report_synthetic_log: cannot write %s or %s\n", argv[1], argv[2]);
    return 1;
  }
  std::fprintf(csv, "tick,horizon_disagreement,ee_error\n");
  // Base orientation: yaw 0.3 rad, then roll 0.1 rad (w, x, y, z).
  const double cy = std::cos(0.15), sy = std::sin(0.15), cr = std::cos(0.05), sr = std::sin(0.05);
  const double quat[4] = {cy * cr, cy * sr, sy * sr, sy * cr};
  const double legs[3] = {0.0, 0.8, -1.6};
  const double arm[6] = {0, 1.80024712612, -0.43946578417, -1.36078134195, 0, 0};
  std::vector<double> horizon_values, ee_values;
  bool ok = true;
  std::int64_t t = 1'700'000'000'000'000;
  for (int tick = 0; tick < kTicks; ++tick, t += 10'000) {
    const double sim_time = 0.01 * tick;
    const bool moving = tick >= kStandTicks;

    concord::robot_state_t s{};
    s.tick = tick;
    s.seq = tick;
    s.sim_time = sim_time;
    s.base_position[0] = 0.003 * tick;
    s.base_position[1] = -0.2;
    s.base_position[2] = 0.38;
    for (int i = 0; i < 4; ++i) s.base_quaternion[i] = quat[i];
    s.num_joints = 18;
    s.q.resize(18);
    for (int i = 0; i < 12; ++i) s.q[static_cast<std::size_t>(i)] = legs[i % 3];
    for (int i = 0; i < 6; ++i) s.q[static_cast<std::size_t>(12 + i)] = arm[i];
    const double theta = moving ? 0.002 * ((7 * tick) % 13) : 0.4;
    s.q[12] = theta;
    s.v.assign(18, 0.0);
    s.tau.assign(18, 0.0);
    s.num_feet = 4;
    s.contact.assign(4, 1);
    ok = ok && w.write(t, concord::channels::ROBOT_STATE, s);
    const double ee = 0.7 * std::sin(0.5 * theta);
    if (moving) ee_values.push_back(ee);

    const int iterations = tick == 60 ? 1 : 2;
    for (int it = 0; it < iterations; ++it) {
      for (const char* sub : kSubsystems) {
        concord::admm_iterate_t m{};
        m.tick = tick;
        m.iteration = it;
        m.subsystem = sub;
        m.sim_time = sim_time;
        m.num_stages = 1;
        m.base_position = {{s.base_position[0], s.base_position[1], 0.38}};
        m.base_quaternion = {{1.0, 0.0, 0.0, 0.0}};
        m.base_linear_velocity = {{moving ? 0.3 : 0.0, 0.0, 0.0}};
        m.base_angular_velocity = rows(1, 3);
        m.nominal_force = {0.0};
        m.num_feet = 0;
        m.contact = std::vector<std::vector<std::int8_t>>(1);
        m.held_up = std::vector<std::vector<std::int8_t>>(1);
        m.foot_position = std::vector<std::vector<std::vector<double>>>(1);
        m.end_effector_position = rows(1, 3);
        m.end_effector_frame = {concord::admm_iterate_t::EE_FRAME_TRUNK};
        m.z = rows(1, 6);
        m.y = rows(1, 6);
        m.wrench = rows(1, 6);
        ok = ok && w.write(t + 100, concord::channels::admm_iterate(sub), m);
      }
      const double P[3] = {0.003 * tick + 0.5, -0.2, 0.38};
      double a = 1e-3 * (tick % 5), b = 5e-4 * (tick % 3);
      if (tick == 0) a = b = 0.5;
      if (tick == 60) {
        a = 2e-3;
        b = 0;
      }
      const bool final_iteration = it == iterations - 1;
      if (!final_iteration) {  // a disagreement that must not count
        a += 1.0;
        b += 0.7;
      }
      const double front[3] = {P[0], P[1], P[2]};
      const double hind[3] = {P[0] + a, P[1], P[2]};
      const double arm_end[3] = {P[0], P[1] + b, P[2]};
      if (tick == 70 && final_iteration) {
        const double off[3] = {P[0] + 1.0, P[1], P[2]};
        ok = ok && w.write(t + 150, concord::channels::subsystem_solution("front"),
                           answer(tick, it, "front", off, true));
      }
      ok = ok && w.write(t + 200 + it, concord::channels::subsystem_solution("front"),
                         answer(tick, it, "front", front, true));
      ok = ok && w.write(t + 210 + it, concord::channels::subsystem_solution("hind"),
                         answer(tick, it, "hind", hind, true));
      ok = ok && w.write(t + 220 + it, concord::channels::subsystem_solution("arm"),
                         answer(tick, it, "arm", arm_end, !(tick == 50)));
      if (final_iteration) {
        const double h = tick == 50 ? a : std::hypot(a, b);
        if (tick > 0) horizon_values.push_back(h);
        std::fprintf(csv, "%d,%.17g,%.17g\n", tick, h, ee);
      }
    }

    concord::admm_status_t st{};
    st.tick = tick;
    st.seq = tick;
    st.iteration = iterations;
    st.num_subsystems = 3;
    st.subsystems = {"front", "hind", "arm"};
    st.num_iterations = iterations;
    st.primal_residual.assign(static_cast<std::size_t>(iterations), 1e-3);
    st.dual_residual.assign(static_cast<std::size_t>(iterations), 1e-3);
    st.rho.assign(static_cast<std::size_t>(iterations), 1e-3);
    st.converged = true;
    ok = ok && w.write(t + 300, concord::channels::ADMM_STATUS, st);

    concord::mpc_timing_t tm{};
    tm.tick = tick;
    tm.seq = tick;
    tm.sim_time = sim_time;
    tm.iteration = iterations;
    tm.tick_time = 2e-3;
    tm.num_subsystems = 3;
    tm.subsystems = {"front", "hind", "arm"};
    tm.solve_time.assign(3, 1e-3);
    tm.solver_busy_time.assign(3, 1e-3);
    tm.num_iterations = iterations;
    tm.critical_compute.assign(static_cast<std::size_t>(iterations), 1e-3);
    tm.critical_cpu.assign(static_cast<std::size_t>(iterations), 1e-3);
    tm.round_trip.assign(static_cast<std::size_t>(iterations), 1e-3);
    ok = ok && w.write(t + 400, concord::channels::MPC_TIMING, tm);
  }
  std::fclose(csv);
  if (!ok) {
    std::fprintf(stderr, "report_synthetic_log: a message did not encode or write\n");
    return 1;
  }
  std::printf("horizon_median %.17g\nhorizon_p90 %.17g\nhorizon_count %zu\n",
              percentile(horizon_values, 50), percentile(horizon_values, 90),
              horizon_values.size());
  std::printf("ee_median %.17g\nee_p90 %.17g\nee_count %zu\nee_from %.17g\n",
              percentile(ee_values, 50), percentile(ee_values, 90), ee_values.size(),
              0.01 * kStandTicks);
  return 0;
}
