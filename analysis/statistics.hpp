#pragma once

/// @file
/// The one statistics type of the log analysis (summary, report, offline re-solve): order
/// statistics of a sample, percentiles interpolated linearly between order statistics (numpy's
/// default).

#include <cstddef>
#include <vector>

namespace concord::analysis {

/// Order statistics of a sample's finite values. All zero for a sample without one.
struct Stats {
  std::size_t count = 0;  ///< finite values
  double mean = 0, median = 0, p90 = 0, p99 = 0, min = 0, max = 0;
};

/// Stats of values (taken by value: sorted inside); NaN and infinite values are left out.
Stats stats_of(std::vector<double> values);

/// The q-th percentile (0..100) of sorted values, linearly interpolated; 0 for an empty vector.
double percentile(const std::vector<double>& sorted, double q);

}  // namespace concord::analysis
