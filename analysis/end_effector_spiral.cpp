#include "analysis/end_effector_spiral.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <ostream>
#include <sstream>
#include <stdexcept>

#include "analysis/run_report.hpp"
#include "analysis/text.hpp"
#include "common/control/motion_command.hpp"
#include "common/control/triangular_spiral.hpp"
#include "concord/lcm/validate.hpp"

namespace concord::analysis {

namespace {

namespace spiral = concord::control::triangular_spiral;
using concord::rbd::Vector3;
using text::fmt;

/// A tick's time may miss t_s by rounding, never by this much (the coordinator's rule too).
constexpr double kTimeTolerance = 1e-6;

bool same_end_effector(const concord::motion_command_t& a, const concord::motion_command_t& b) {
  return std::equal(std::begin(a.end_effector), std::end(a.end_effector),
                    std::begin(b.end_effector)) &&
         a.end_effector_trajectory == b.end_effector_trajectory &&
         a.end_effector_radius == b.end_effector_radius &&
         a.end_effector_frequency == b.end_effector_frequency;
}

std::string json_number(double x) {
  if (!std::isfinite(x)) return "null";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

std::string mm(double metres) { return fmt("%.2f", 1e3 * metres) + " mm"; }

}  // namespace

std::vector<SpiralScore> score_spirals(const RunLog& run, EndEffector& ee,
                                       std::vector<SpiralSample>* samples) {
  std::vector<SpiralScore> out;
  if (!ee.enabled()) return out;
  // The spirals: a command that starts one (not the same end-effector request again).
  const concord::motion_command_t* previous = nullptr;
  for (const auto& logged : run.active_commands) {
    const auto& c = logged.msg;
    if (control::kEndEffectorTrajectoryNames.parse(c.end_effector_trajectory) ==
            control::EndEffectorTrajectory::kTriangularSpiral &&
        !(previous && same_end_effector(*previous, c))) {
      SpiralScore s;
      s.index = static_cast<int>(out.size()) + 1;
      s.command_time = c.sim_time;
      s.start = c.sim_time + spiral::kApproach;
      out.push_back(s);
    }
    previous = &c;
  }
  // The valid robot states in time order (the simulator re-publishes a state it waits on: the
  // first of each sim time counts).
  std::vector<const concord::robot_state_t*> states;
  for (const auto& logged : run.robot_states) {
    if (concord::lcmutil::find_error(logged.msg, -1)) continue;
    if (!states.empty() && !(logged.msg.sim_time > states.back()->sim_time)) continue;
    states.push_back(&logged.msg);
  }
  for (SpiralScore& s : out) {
    const auto first = std::find_if(states.begin(), states.end(), [&](const auto* st) {
      return st->sim_time >= s.start - kTimeTolerance;
    });
    if (first == states.end()) continue;
    s.anchored = true;
    s.anchor =
        Vector3((*first)->base_position[0], (*first)->base_position[1], (*first)->base_position[2]);
    const Vector3 c = spiral::centre(s.anchor);
    double sum = 0, max = 0;
    std::size_t off_floor = 0, n = 0;
    double last = s.start;
    for (auto it = first; it != states.end(); ++it) {
      const concord::robot_state_t& st = **it;
      const double tau = st.sim_time - s.start;
      if (tau > spiral::kDuration + kTimeTolerance) break;
      bool down = true;
      for (std::int8_t contact : st.contact) down = down && contact != 0;
      off_floor += down ? 0 : 1;
      Vector3 p;
      if (!ee.world_position(st, p)) continue;
      const Vector3 ref = spiral::position(c, tau);
      const double e = (p - ref).norm();
      sum += e * e;
      max = std::max(max, e);
      ++n;
      last = st.sim_time;
      if (samples) samples->push_back({s.index, tau, st.sim_time, ref, p});
    }
    s.states = n;
    s.covered = last - s.start;
    const double period = run.robot_states.size() >= 2 ? 0.011 : 0.0;  // one 100 Hz tick, rounded
    s.complete = n > 0 && s.covered >= spiral::kDuration - period;
    if (n > 0) {
      s.rms_error = std::sqrt(sum / static_cast<double>(n));
      s.max_error = max;
      s.off_floor_share = static_cast<double>(off_floor) / static_cast<double>(n);
    }
    s.trotting = s.off_floor_share > kSpiralTrotShare;
    s.pass = s.complete && s.rms_error < (s.trotting ? kSpiralRmsTrotting : kSpiralRmsStanding) &&
             s.max_error < kSpiralMaxError;
  }
  // The controller's own references (stage 0 of the first logged iterate of each tick) against
  // the definition, where they are world-frame targets inside a window.
  for (const auto& [subsystem, list] : run.iterates) {
    for (const auto& logged : list) {
      const auto& m = logged.msg;
      if (m.num_stages < 1 || m.end_effector_position.empty() || m.end_effector_frame.empty() ||
          m.end_effector_position[0].size() != 3 ||
          m.end_effector_frame[0] != concord::admm_iterate_t::EE_FRAME_WORLD) {
        continue;
      }
      for (SpiralScore& s : out) {
        const double tau = m.sim_time - s.start;
        if (!s.anchored || tau < -kTimeTolerance || tau > spiral::kDuration + kTimeTolerance)
          continue;
        const Vector3 logged_ref(m.end_effector_position[0][0], m.end_effector_position[0][1],
                                 m.end_effector_position[0][2]);
        const double d = (logged_ref - spiral::position(spiral::centre(s.anchor), tau)).norm();
        s.reference_mismatch =
            std::isnan(s.reference_mismatch) ? d : std::max(s.reference_mismatch, d);
        ++s.references_checked;
      }
    }
  }
  return out;
}

bool spirals_pass(const std::vector<SpiralScore>& spirals, std::uint64_t falls) {
  if (spirals.empty() || falls > 0) return false;
  return std::all_of(spirals.begin(), spirals.end(), [](const SpiralScore& s) { return s.pass; });
}

void write_spiral_text(std::ostream& o, const std::vector<SpiralScore>& spirals,
                       std::uint64_t falls) {
  for (const SpiralScore& s : spirals) {
    o << "spiral " << s.index << "     triangular spiral (docs/motions.md), command at "
      << fmt("%.3f", s.command_time) << " s, t_s " << fmt("%.3f", s.start) << " s";
    if (!s.anchored) {
      o << ": no robot state at or after t_s\n";
      continue;
    }
    o << ", anchor (trunk at t_s) (" << fmt("%.4f", s.anchor[0]) << ", " << fmt("%.4f", s.anchor[1])
      << ", " << fmt("%.4f", s.anchor[2]) << ") m, " << (s.trotting ? "trotting" : "standing")
      << " (a foot off the floor in " << fmt("%.0f", 100 * s.off_floor_share)
      << " % of the states)\n";
    o << "             world-frame end-effector error against the definition: RMS "
      << mm(s.rms_error) << ", max " << mm(s.max_error) << " over " << s.states << " robot states, "
      << fmt("%.2f", s.covered) << " of " << fmt("%.0f", spiral::kDuration) << " s; "
      << (s.pass ? "pass" : "miss") << " (RMS < "
      << mm(s.trotting ? kSpiralRmsTrotting : kSpiralRmsStanding) << ", max < "
      << mm(kSpiralMaxError) << (s.complete ? "" : ", the whole 12 s") << ")\n";
    o << "             the controller's stage-0 references: ";
    if (s.references_checked == 0) {
      o << "not logged\n";
    } else {
      o << "within " << fmt("%.3g", s.reference_mismatch) << " m of the definition ("
        << s.references_checked << " iterates)\n";
    }
  }
  if (!spirals.empty()) {
    o << "spirals      " << (spirals_pass(spirals, falls) ? "pass" : "fail") << " (every spiral"
      << (falls > 0 ? ", and the run fell" : ", no fall") << ")\n";
  }
}

void write_spiral_csv(std::ostream& out, const std::vector<SpiralSample>& samples) {
  out << "spiral,tau,sim_time,ref_x,ref_y,ref_z,ee_x,ee_y,ee_z,error\n";
  for (const SpiralSample& s : samples) {
    out << s.spiral << "," << fmt("%.6f", s.tau) << "," << fmt("%.6f", s.sim_time);
    for (int i = 0; i < 3; ++i) out << "," << fmt("%.9g", s.reference[i]);
    for (int i = 0; i < 3; ++i) out << "," << fmt("%.9g", s.actual[i]);
    out << "," << fmt("%.9g", (s.actual - s.reference).norm()) << "\n";
  }
}

std::vector<std::string> spiral_json_lines(const std::vector<SpiralScore>& spirals,
                                           std::uint64_t falls) {
  std::vector<std::string> lines;
  auto add = [&](const std::string& key, const std::string& value) {
    lines.push_back("  \"" + key + "\": " + value);
  };
  add("end_effector_spirals", std::to_string(spirals.size()));
  for (const SpiralScore& s : spirals) {
    const std::string k = "end_effector_spiral" + std::to_string(s.index) + "_";
    add(k + "start_s", json_number(s.start));
    add(k + "gait", s.trotting ? "\"trot\"" : "\"stand\"");
    add(k + "states", std::to_string(s.states));
    add(k + "covered_s", json_number(s.covered));
    add(k + "rms_error_m", json_number(s.rms_error));
    add(k + "max_error_m", json_number(s.max_error));
    add(k + "rms_bound_m", json_number(s.trotting ? kSpiralRmsTrotting : kSpiralRmsStanding));
    add(k + "max_bound_m", json_number(kSpiralMaxError));
    add(k + "reference_mismatch_m", json_number(s.reference_mismatch));
    add(k + "pass", s.pass ? "true" : "false");
  }
  add("end_effector_spirals_pass", spirals_pass(spirals, falls) ? "true" : "false");
  return lines;
}

void add_to_json_file(const std::string& path, const std::vector<std::string>& lines,
                      const std::string& key_prefix) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path + ": " + std::strerror(errno));
  std::vector<std::string> kept;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("  \"" + key_prefix, 0) == 0) continue;  // an earlier report's
    kept.push_back(line);
  }
  // The object's body: from the line "{" to the line "}" (concord_log_summary --json's shape).
  if (kept.size() < 2 || kept.front() != "{" || kept.back() != "}")
    throw std::runtime_error(path + ": not the flat JSON object of concord_log_summary --json");
  kept.pop_back();
  std::ostringstream o;
  for (std::size_t i = 0; i < kept.size(); ++i) {
    std::string line = kept[i];
    if (i > 0 && i + 1 == kept.size() && !line.empty() && line.back() != ',') line += ",";
    o << line << "\n";
  }
  for (std::size_t i = 0; i < lines.size(); ++i)
    o << lines[i] << (i + 1 < lines.size() ? "," : "") << "\n";
  o << "}\n";
  std::ofstream f(path);
  if (!f) throw std::runtime_error("cannot write " + path + ": " + std::strerror(errno));
  f << o.str();
  f.close();
  if (!f) throw std::runtime_error("error writing " + path);
}

}  // namespace concord::analysis
