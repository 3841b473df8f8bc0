#include "quad/roles/samples.h"

#include <algorithm>

namespace quad::roles {

double control_step(const RoleSetup& s, long k, long last) {
  if (s.lockstep() || last < 0) return s.control_dt;
  return std::min(static_cast<double>(k - last) * s.control_dt, s.deadline_s);
}

}  // namespace quad::roles
