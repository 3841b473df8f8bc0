// What quad/inputs/input_guard.h needs to know of a loop sample's numbers: whether every
// floating-point field is finite and within +-kMaxMagnitude, and the norm of its quaternion if it
// has one (measurement and truth: q_WB; attitude setpoint: q_d). One overload per loop type.
#pragma once

#include <array>
#include <cmath>
#include <initializer_list>

#include "Quad.h"
#include "quad/inputs/input_guard.h"

namespace quad::dds {

namespace content_detail {
template <std::size_t N>
bool finite(const std::array<double, N>& a) {
  for (double x : a)
    if (!(std::abs(x) <= kMaxMagnitude)) return false;  // NaN compares false
  return true;
}
inline bool finite(double x) { return std::abs(x) <= kMaxMagnitude; }
template <typename... T>
bool all_finite(const T&... fields) {
  return (finite(fields) && ...);
}
inline double norm(const std::array<double, 4>& q) {
  return std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
}
inline SampleContent with_quaternion(bool finite, const std::array<double, 4>& q) {
  SampleContent c;
  c.finite = finite;
  c.has_quaternion = true;
  c.quaternion_norm = norm(q);
  return c;
}
inline SampleContent plain(bool finite) {
  SampleContent c;
  c.finite = finite;
  return c;
}
}  // namespace content_detail

inline SampleContent content_of(const quad_msgs::Measurement& m) {
  using namespace content_detail;
  return with_quaternion(all_finite(m.header().t(), m.p_W(), m.q_WB(), m.w_B(), m.v_W()), m.q_WB());
}
inline SampleContent content_of(const quad_msgs::Truth& m) {
  using namespace content_detail;
  return with_quaternion(all_finite(m.header().t(), m.p_W(), m.v_W(), m.q_WB(), m.w_B(),
                                    m.rotor_speeds(), m.applied_wrench(), m.wind_W()),
                         m.q_WB());
}
inline SampleContent content_of(const quad_msgs::Estimate& m) {
  using namespace content_detail;
  return plain(all_finite(m.header().t(), m.p_hat_W(), m.v_hat_W(), m.p_hat_dot_W(),
                          m.v_hat_dot_free_W(), m.b3_W(), m.p_tilde_W()));
}
inline SampleContent content_of(const quad_msgs::AttitudeSetpoint& m) {
  using namespace content_detail;
  return with_quaternion(all_finite(m.header().t(), m.thrust(), m.q_d(), m.w_d_B(), m.w_d_dot_B(),
                                    m.p_d_W(), m.v_d_W(), m.u_W()),
                         m.q_d());
}
inline SampleContent content_of(const quad_msgs::Actuator& m) {
  using namespace content_detail;
  return plain(all_finite(m.header().t(), m.thrust(), m.tau_B(), m.theta_hat()));
}

}  // namespace quad::dds
