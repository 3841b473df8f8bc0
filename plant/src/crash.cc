#include "quad/plant/crash.h"

#include <cmath>
#include <cstdio>

namespace quad {
namespace {
std::string beyond(const char* what, double value, double bound, const char* unit) {
  char text[96];
  std::snprintf(text, sizeof text, "%s %.2g %s beyond %.0e", what, value, unit, bound);
  return text;
}
}  // namespace

std::string crash_reason(const RigidBodyState& x, const CrashBounds& b) {
  if (!x.p_W.allFinite() || !x.v_W.allFinite() || !x.w_B.allFinite() || !x.Q_WB.eps.allFinite() ||
      !std::isfinite(x.Q_WB.eta))
    return "a state that is not finite";
  if (x.p_W.norm() > b.max_position) return beyond("position", x.p_W.norm(), b.max_position, "m");
  if (x.v_W.norm() > b.max_speed) return beyond("speed", x.v_W.norm(), b.max_speed, "m/s");
  if (x.w_B.norm() > b.max_rate) return beyond("body rate", x.w_B.norm(), b.max_rate, "rad/s");
  return "";
}

}  // namespace quad
