#include "quad/dds/codec.h"

namespace quad::dds {
namespace {

std::array<double, 3> arr(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
std::array<double, 4> arr(const Quat& q) { return {q.eta, q.eps.x(), q.eps.y(), q.eps.z()}; }
Vec3 vec(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
Quat quat(const std::array<double, 4>& a) { return {a[0], Vec3(a[1], a[2], a[3])}; }

template <typename Msg>
void stamp(Msg& m, const Stamp& s) {
  m.vehicle_id(s.vehicle_id);
  m.header().step(static_cast<unsigned long long>(s.step));
  m.header().t(s.t);
  m.header().send_time_ns(0);  // the writer stamps it (writer.h)
}

}  // namespace

quad_msgs::Measurement to_measurement(const Stamp& s, const RigidBodyState& x,
                                      std::uint32_t fresh) {
  quad_msgs::Measurement m;
  stamp(m, s);
  m.p_W(arr(x.p_W));
  m.q_WB(arr(x.Q_WB));
  m.w_B(arr(x.w_B));
  m.v_W(arr(x.v_W));
  m.fresh(fresh);
  return m;
}

quad_msgs::Truth to_truth(const Stamp& s, const RigidBodyState& x, const PlantTruth& p) {
  quad_msgs::Truth m;
  stamp(m, s);
  m.p_W(arr(x.p_W));
  m.v_W(arr(x.v_W));
  m.q_WB(arr(x.Q_WB));
  m.w_B(arr(x.w_B));
  m.rotor_speeds(std::array<double, 4>{p.rotor_speeds[0], p.rotor_speeds[1], p.rotor_speeds[2],
                                       p.rotor_speeds[3]});
  m.applied_wrench(std::array<double, 4>{p.applied.thrust, p.applied.tau_B.x(), p.applied.tau_B.y(),
                                         p.applied.tau_B.z()});
  m.wind_W(arr(p.wind_W));
  return m;
}

quad_msgs::Estimate to_estimate(const Stamp& s, const ObserverOutput& e) {
  quad_msgs::Estimate m;
  stamp(m, s);
  m.p_hat_W(arr(e.p_hat_W));
  m.v_hat_W(arr(e.v_hat_W));
  m.p_hat_dot_W(arr(e.p_hat_dot_W));
  m.v_hat_dot_free_W(arr(e.v_hat_dot_free_W));
  m.b3_W(arr(e.b3_W));
  m.p_tilde_W(arr(e.p_tilde_W));
  return m;
}

quad_msgs::AttitudeSetpoint to_setpoint(const Stamp& s, const PositionOutput& o,
                                        const TrajectorySample& ref) {
  quad_msgs::AttitudeSetpoint m;
  stamp(m, s);
  m.thrust(o.thrust);
  m.q_d(arr(o.Q_d));
  m.w_d_B(arr(o.w_d_B));
  m.w_d_dot_B(arr(o.w_d_dot_B));
  m.p_d_W(arr(ref.p_W));
  m.v_d_W(arr(ref.v_W));
  m.u_W(arr(o.u_W));
  m.flags((o.tilt_limited ? 1u : 0u) | (o.thrust_limited ? 2u : 0u) | (o.singular ? 4u : 0u));
  return m;
}

quad_msgs::Actuator to_actuator(const Stamp& s, double thrust, const AttitudeOutput& a) {
  quad_msgs::Actuator m;
  stamp(m, s);
  m.thrust(thrust);
  m.tau_B(arr(a.tau_B));
  m.theta_hat(arr(a.theta_hat));
  return m;
}

quad_msgs::Mission to_mission(unsigned vehicle_id, const TrajectorySpec& spec, double dt,
                              long steps, long long send_ns) {
  quad_msgs::Mission m;
  m.vehicle_id(vehicle_id);
  m.send_time_ns(send_ns);
  m.kind(static_cast<unsigned>(spec.kind));
  m.centre_W(arr(spec.centre_W));
  m.radius_x(spec.radius_x);
  m.radius_y(spec.radius_y);
  m.period(spec.period);
  m.phase(spec.phase);
  m.z_amplitude(spec.z_amplitude);
  m.z_period(spec.z_period);
  m.z_phase(spec.z_phase);
  m.dt(dt);
  m.steps(static_cast<unsigned long long>(steps));
  return m;
}

RigidBodyState from_measurement(const quad_msgs::Measurement& m) {
  RigidBodyState x;
  x.p_W = vec(m.p_W());
  x.Q_WB = quat(m.q_WB());
  x.w_B = vec(m.w_B());
  x.v_W = vec(m.v_W());
  return x;
}

RigidBodyState from_truth(const quad_msgs::Truth& m) {
  RigidBodyState x;
  x.p_W = vec(m.p_W());
  x.v_W = vec(m.v_W());
  x.Q_WB = quat(m.q_WB());
  x.w_B = vec(m.w_B());
  return x;
}

PlantTruth plant_truth_of(const quad_msgs::Truth& m) {
  PlantTruth p;
  const auto& w = m.rotor_speeds();
  p.rotor_speeds = Vec4(w[0], w[1], w[2], w[3]);
  const auto& a = m.applied_wrench();
  p.applied = {a[0], Vec3(a[1], a[2], a[3])};
  p.wind_W = vec(m.wind_W());
  return p;
}

ObserverOutput from_estimate(const quad_msgs::Estimate& m) {
  ObserverOutput e;
  e.p_hat_W = vec(m.p_hat_W());
  e.v_hat_W = vec(m.v_hat_W());
  e.p_hat_dot_W = vec(m.p_hat_dot_W());
  e.v_hat_dot_free_W = vec(m.v_hat_dot_free_W());
  e.b3_W = vec(m.b3_W());
  e.p_tilde_W = vec(m.p_tilde_W());
  return e;
}

PositionOutput from_setpoint(const quad_msgs::AttitudeSetpoint& m, TrajectorySample* ref) {
  PositionOutput o;
  o.thrust = m.thrust();
  o.Q_d = quat(m.q_d());
  o.w_d_B = vec(m.w_d_B());
  o.w_d_dot_B = vec(m.w_d_dot_B());
  o.u_W = vec(m.u_W());
  o.tilt_limited = (m.flags() & 1u) != 0;
  o.thrust_limited = (m.flags() & 2u) != 0;
  o.singular = (m.flags() & 4u) != 0;
  if (ref) {
    ref->p_W = vec(m.p_d_W());
    ref->v_W = vec(m.v_d_W());
    ref->a_W.setZero();
    ref->j_W.setZero();
  }
  return o;
}

AttitudeOutput from_actuator(const quad_msgs::Actuator& m, double* thrust) {
  AttitudeOutput a;
  a.tau_B = vec(m.tau_B());
  a.theta_hat = vec(m.theta_hat());
  if (thrust) *thrust = m.thrust();
  return a;
}

TrajectorySpec from_mission(const quad_msgs::Mission& m) {
  TrajectorySpec s;
  s.kind = static_cast<TrajectoryKind>(m.kind());
  s.centre_W = vec(m.centre_W());
  s.radius_x = m.radius_x();
  s.radius_y = m.radius_y();
  s.period = m.period();
  s.phase = m.phase();
  s.z_amplitude = m.z_amplitude();
  s.z_period = m.z_period();
  s.z_phase = m.z_phase();
  return s;
}

std::optional<TrajectorySpec> valid_mission(const quad_msgs::Mission& m) {
  if (m.kind() > static_cast<unsigned>(TrajectoryKind::FigureEight)) return std::nullopt;
  TrajectorySpec s = from_mission(m);
  if (!s.check().empty()) return std::nullopt;
  return s;
}

roles::MeasurementSample measurement_sample(const quad_msgs::Measurement& m) {
  return {stamp_of(m), from_measurement(m), m.fresh()};
}

roles::EstimateSample estimate_sample(const quad_msgs::Estimate& m) {
  return {stamp_of(m), from_estimate(m)};
}

roles::SetpointSample setpoint_sample(const quad_msgs::AttitudeSetpoint& m) {
  roles::SetpointSample s;
  s.stamp = stamp_of(m);
  s.setpoint = from_setpoint(m, &s.reference);
  return s;
}

roles::ActuatorSample actuator_sample(const quad_msgs::Actuator& m) {
  roles::ActuatorSample s;
  s.stamp = stamp_of(m);
  s.output = from_actuator(m, &s.thrust);
  s.strength = m.strength();
  return s;
}

quad_msgs::Estimate to_message(const roles::EstimateSample& s) {
  return to_estimate(s.stamp, s.estimate);
}

quad_msgs::AttitudeSetpoint to_message(const roles::SetpointSample& s) {
  return to_setpoint(s.stamp, s.setpoint, s.reference);
}

quad_msgs::Actuator to_message(const roles::ActuatorSample& s) {
  quad_msgs::Actuator m = to_actuator(s.stamp, s.thrust, s.output);
  m.strength(s.strength);
  return m;
}

quad_msgs::PlantStatus to_message(const roles::PlantStatusSample& s, long long send_ns) {
  quad_msgs::PlantStatus m;
  m.vehicle_id(s.vehicle_id);
  m.send_time_ns(send_ns);
  m.failsafe(static_cast<unsigned>(s.phase));
  m.failsafe_entries(s.failsafe_entries);
  m.command_age_s(s.command_age_s);
  return m;
}

}  // namespace quad::dds
