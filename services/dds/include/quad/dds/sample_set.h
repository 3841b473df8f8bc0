// Sample sets (idl/Quad.idl): on the wire, a loop topic carries one set per step and writer
// holding the samples of every vehicle that writer serves, instead of one sample per vehicle.
// Writer<Msg> gathers what a process writes and sends it as one set when the process's step
// is over (Node::flush_sets, after each run of the handler); Reader<Msg> unpacks each set
// and handles its samples one by one, as before (faults, input guard, ownership, meter).
//
// Why: a DDS sample costs about 10 us of CPU across the processes on this machine (writer,
// transport, wake-ups, reader history), 35 times a vehicle's control step; with one sample
// per vehicle and topic, the fleet's throughput stopped growing beyond a few vehicles
// (docs/performance.md).
#pragma once

#include <algorithm>
#include <cstddef>
#include <type_traits>

#include "QuadPubSubTypes.h"

namespace quad::dds {

// set_of<Msg>::type: the set type carrying Msg on the wire, and its PubSubType; Msg without
// one (a configuration or status message) goes out one sample at a time.
template <typename Msg>
struct set_of {};
template <>
struct set_of<quad_msgs::Measurement> {
  using type = quad_msgs::MeasurementSet;
  using pubsub = quad_msgs::MeasurementSetPubSubType;
};
template <>
struct set_of<quad_msgs::Truth> {
  using type = quad_msgs::TruthSet;
  using pubsub = quad_msgs::TruthSetPubSubType;
};
template <>
struct set_of<quad_msgs::Estimate> {
  using type = quad_msgs::EstimateSet;
  using pubsub = quad_msgs::EstimateSetPubSubType;
};
template <>
struct set_of<quad_msgs::AttitudeSetpoint> {
  using type = quad_msgs::AttitudeSetpointSet;
  using pubsub = quad_msgs::AttitudeSetpointSetPubSubType;
};
template <>
struct set_of<quad_msgs::Actuator> {
  using type = quad_msgs::ActuatorSet;
  using pubsub = quad_msgs::ActuatorSetPubSubType;
};

template <typename Msg, typename = void>
struct has_set : std::false_type {};
template <typename Msg>
struct has_set<Msg, std::void_t<typename set_of<Msg>::type>> : std::true_type {};

inline constexpr std::size_t kSampleSetMax = quad_msgs::kSampleSetMax;

// Vehicles per part of the sets of a process serving `served` vehicles. Lock-step: one part
// up to kSampleSetMax vehicles, then parts of it: the fewest deliveries a step (each costs its
// reader ~8 system calls in Debian's Fast DDS, and a wake-up; interleaved at 64 vehicles one
// part made 34 % more steps/s than three, at 128 two parts of 64 12 % more than three of 43:
// docs/performance.md). Real time: a fleet of 32 to 191 goes out in two or three parts of
// nearly equal size (15 vehicles at least), a larger one in parts of kSampleSetMax; a writer
// sends a part as soon as it is complete (Writer::write), so that the next process works on
// one part on one core while this one makes the next on the other.
constexpr std::size_t set_part_vehicles(std::size_t served, bool lockstep) {
  if (lockstep) return std::clamp<std::size_t>(served, 1, kSampleSetMax);
  const std::size_t parts = std::clamp<std::size_t>(served / 16, 1, 3);
  return std::clamp<std::size_t>((served + parts - 1) / parts, 1, kSampleSetMax);
}

}  // namespace quad::dds
