// integration_log_probe: figures the integration scripts need from a log beyond the summary.
//
//   integration_log_probe LOG joint-speed T0 T1   mean |v_joint| (rad/s) over the robot states with
//                                                 T0 <= sim_time <= T1 (all joints), and their
//                                                 count
//   integration_log_probe LOG sim-time            first and last sim time of the robot states
//
// Prints "<value> <count>" on one line; exit 1 when no state falls in the window or the log cannot
// be read, 2 on bad usage.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "tools/log_reader.hpp"

namespace {

class JointSpeed : public concord::tools::LogVisitor {
 public:
  JointSpeed(double t0, double t1) : t0_(t0), t1_(t1) {}
  void on_robot_state(std::int64_t, const concord::robot_state_t& m) override {
    if (!(m.sim_time >= t0_ && m.sim_time <= t1_)) return;
    ++states;
    for (const double v : m.v) {
      sum += std::abs(v);
      ++values;
    }
  }
  double sum = 0;
  long values = 0, states = 0;

 private:
  double t0_, t1_;
};

class SimTime : public concord::tools::LogVisitor {
 public:
  void on_robot_state(std::int64_t, const concord::robot_state_t& m) override {
    if (states == 0) first = m.sim_time;
    last = m.sim_time;
    ++states;
  }
  double first = 0, last = 0;
  long states = 0;
};

int usage() {
  std::fprintf(stderr,
               "usage: integration_log_probe LOG joint-speed T0 T1\n"
               "       integration_log_probe LOG sim-time\n");
  return 2;
}

bool number(const char* text, double& value) {
  char* end = nullptr;
  value = std::strtod(text, &end);
  return end != text && *end == '\0' && std::isfinite(value);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  const std::string log = argv[1], what = argv[2];
  try {
    if (what == "joint-speed" && argc == 5) {
      double t0 = 0, t1 = 0;
      if (!number(argv[3], t0) || !number(argv[4], t1)) return usage();
      JointSpeed probe(t0, t1);
      concord::tools::read_log(log, probe);
      if (probe.values == 0) {
        std::fprintf(stderr, "integration_log_probe: no robot state with %g <= t <= %g s in %s\n",
                     t0, t1, log.c_str());
        return 1;
      }
      std::printf("%.6f %ld\n", probe.sum / static_cast<double>(probe.values), probe.states);
      return 0;
    }
    if (what == "sim-time" && argc == 3) {
      SimTime probe;
      concord::tools::read_log(log, probe);
      if (probe.states == 0) {
        std::fprintf(stderr, "integration_log_probe: no robot state in %s\n", log.c_str());
        return 1;
      }
      std::printf("%.6f %.6f\n", probe.first, probe.last);
      return 0;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "integration_log_probe: %s\n", e.what());
    return 1;
  }
  return usage();
}
