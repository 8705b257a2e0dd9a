#pragma once
// One health line per period of simulated time for a fault that may recur every tick, with the
// number of occurrences it stands for (the plan fallback's and the lateness rule's lines).

namespace concord::coordinator {

class LineThrottle {
 public:
  /// period_s: simulated seconds between two lines.
  explicit LineThrottle(double period_s = 1.0) : period_(period_s) {}
  /// Counts one occurrence at sim time now_s. Returns, when a line is due (the first occurrence,
  /// or period_s after the last line), the number of occurrences since the last line, this one
  /// included, and starts a new count; otherwise 0.
  int count(double now_s) {
    ++since_told_;
    if (told_at_ >= 0 && now_s < told_at_ + period_) return 0;
    const int n = since_told_;
    told_at_ = now_s;
    since_told_ = 0;
    return n;
  }

 private:
  double period_;
  double told_at_ = -1;  ///< s, sim time of the last line (-1: none yet)
  int since_told_ = 0;
};

}  // namespace concord::coordinator
