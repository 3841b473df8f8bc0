// Conversions between the library structs and the DDS messages of idl/Quad.idl. The only
// place that knows both; doubles are copied as they are, so a lock-stepped distributed run can
// reproduce the single-process numbers bit for bit.
#pragma once

#include <optional>

#include "Quad.h"
#include "quad/loop/vehicle_loop.h"
#include "quad/roles/samples.h"

namespace quad::dds {

using roles::Stamp;

quad_msgs::Measurement to_measurement(const Stamp& s, const RigidBodyState& x,
                                      std::uint32_t fresh = kFreshIdeal);
quad_msgs::Truth to_truth(const Stamp& s, const RigidBodyState& x, const PlantTruth& p = {});
quad_msgs::Estimate to_estimate(const Stamp& s, const ObserverOutput& e);
quad_msgs::AttitudeSetpoint to_setpoint(const Stamp& s, const PositionOutput& o,
                                        const TrajectorySample& ref);
quad_msgs::Actuator to_actuator(const Stamp& s, double thrust, const AttitudeOutput& a);
// `send_ns`: the send stamp (Node::clock()).
quad_msgs::Mission to_mission(unsigned vehicle_id, const TrajectorySpec& spec, double dt,
                              long steps, long long send_ns);

template <typename Msg>
Stamp stamp_of(const Msg& m) {
  return {m.vehicle_id(), static_cast<long>(m.header().step()), m.header().t()};
}

// Measured quantities: p_W, Q_WB, w_B (v stays zero: it is not measured).
RigidBodyState from_measurement(const quad_msgs::Measurement& m);
RigidBodyState from_truth(const quad_msgs::Truth& m);
// Rotor speeds, applied wrench and wind of a truth sample.
PlantTruth plant_truth_of(const quad_msgs::Truth& m);
ObserverOutput from_estimate(const quad_msgs::Estimate& m);
// Setpoint and the reference it was computed for (p_d, v_d; a_d, j_d are not carried).
PositionOutput from_setpoint(const quad_msgs::AttitudeSetpoint& m, TrajectorySample* ref = nullptr);
AttitudeOutput from_actuator(const quad_msgs::Actuator& m, double* thrust = nullptr);
TrajectorySpec from_mission(const quad_msgs::Mission& m);
// A mission sample's trajectory, if it is of a kind this build knows and its numbers are
// valid (TrajectorySpec::check); nothing otherwise.
std::optional<TrajectorySpec> valid_mission(const quad_msgs::Mission& m);

// The role services' samples (quad/roles/samples.h) from and to the messages. A loop message
// is made without a send time: its writer stamps it (writer.h).
roles::MeasurementSample measurement_sample(const quad_msgs::Measurement& m);
roles::EstimateSample estimate_sample(const quad_msgs::Estimate& m);
roles::SetpointSample setpoint_sample(const quad_msgs::AttitudeSetpoint& m);
roles::ActuatorSample actuator_sample(const quad_msgs::Actuator& m);
quad_msgs::Estimate to_message(const roles::EstimateSample& s);
quad_msgs::AttitudeSetpoint to_message(const roles::SetpointSample& s);
quad_msgs::Actuator to_message(const roles::ActuatorSample& s);
quad_msgs::PlantStatus to_message(const roles::PlantStatusSample& s, long long send_ns);

}  // namespace quad::dds
