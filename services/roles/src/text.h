// Small text helpers of the role services' events (std only: the services do no I/O).
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace quad::roles {

// A steady-clock interval in seconds.
inline double seconds(std::int64_t ns) { return static_cast<double>(ns) * 1e-9; }

// `x` with `digits` decimals.
inline std::string fixed(double x, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

}  // namespace quad::roles
