#include "coordinator/fault_rules/lateness.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace concord::coordinator {

Lateness::Lateness(double period_s)
    : period_(period_s),
      times_(static_cast<std::size_t>(std::max(1.0, std::round(kWindow / period_s))), 0.0) {}

Lateness::Verdict Lateness::judge(double tick_time_s, double sim_time_s, std::int64_t tick) {
  Verdict v;
  sum_ += tick_time_s - times_[next_];
  times_[next_] = tick_time_s;
  next_ = (next_ + 1) % times_.size();
  count_ = std::min(count_ + 1, times_.size());
  const double mean = sum_ / static_cast<double>(count_);
  if (tick_time_s > period_) {
    ++late_ticks_;
    if (const int n = lines_.count(sim_time_s)) {
      char text[200];
      std::snprintf(text, sizeof text,
                    "tick %lld took %.1f ms, over the %.1f ms control period (%d late since the "
                    "last such line; the last %zu ticks %.1f ms on average)",
                    static_cast<long long>(tick), 1e3 * tick_time_s, 1e3 * period_, n, count_,
                    1e3 * mean);
      v.late_line = text;
    }
  }
  if (count_ == times_.size() && mean > period_) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "the last %zu ticks took %.1f ms on average, longer than the %.1f ms control "
                  "period: the round trip to the solvers outgrows it, the commands come too late",
                  count_, 1e3 * mean, 1e3 * period_);
    v.stop_why = text;
  }
  return v;
}

}  // namespace concord::coordinator
