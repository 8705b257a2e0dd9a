#pragma once
// Forwarding header: the run summary moved to analysis/run_summary.hpp and its statistics to
// analysis/statistics.hpp (namespace concord::analysis). Kept until tools/resolve_lib and its users
// include the analysis headers.

#include "analysis/run_summary.hpp"
#include "analysis/statistics.hpp"

namespace concord::tools {
using namespace concord::analysis;
}  // namespace concord::tools
