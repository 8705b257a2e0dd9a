#pragma once

/// @file
/// Number formatting shared by the summary's and the report's text (internal to analysis/).

#include <cstdio>
#include <string>

namespace concord::analysis::text {

/// value formatted with one printf conversion (e.g. "%.3f").
inline std::string fmt(const char* format, double value) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

/// seconds as "12.34 ms".
inline std::string ms(double seconds) { return fmt("%.2f", 1e3 * seconds) + " ms"; }

}  // namespace concord::analysis::text
