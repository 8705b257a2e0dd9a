#pragma once
// Forwarding header: the log reader moved to analysis/log_reader.hpp (namespace concord::analysis).
// Kept until tools/resolve_lib and its users include the analysis headers.

#include "analysis/log_reader.hpp"

namespace concord::tools {
using namespace concord::analysis;
}  // namespace concord::tools
