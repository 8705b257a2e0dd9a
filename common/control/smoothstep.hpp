#pragma once
// The smoothstep blend, written once: every smooth start, stop and hand-over of a reference (a
// swing foot's travel, a landing, the trunk's sway growing, the arm's approach, the safe stop).

#include <algorithm>

namespace concord::control {

/// x clamped into [0, 1], then x^2 (3 - 2 x): 0 at 0, 1 at 1, zero slope at both ends (C1).
inline double smoothstep(double x) {
  x = std::clamp(x, 0.0, 1.0);
  return x * x * (3 - 2 * x);
}

/// The slope of smoothstep at x: 6 x (1 - x) inside (0, 1), 0 outside.
inline double smoothstep_slope(double x) { return x <= 0 || x >= 1 ? 0.0 : 6 * x * (1 - x); }

}  // namespace concord::control
