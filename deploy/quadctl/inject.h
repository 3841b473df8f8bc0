// quadctl inject: bad loop samples for the input guard (quad/inputs/input_guard.h) to refuse. It
// reads the topic, takes a vehicle's latest real sample as the template, and writes copies
// with one thing wrong:
//   nan, inf         the first floating-point field (position, thrust, ...) NaN or +infinity
//   quaternion       the quaternion scaled to norm 1.5 (measurement, attitude_setpoint)
//   past, future     the step moved back or ahead by `steps`
//   unknown-vehicle  the vehicle id replaced by one the scenario does not have
// Exit: 0 every sample written, 1 no template arrived in time, 2 bad input.
#pragma once

#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>

#include "Quad.h"
#include "tool_node.h"

namespace quad::inject {

enum class Kind { Nan, Inf, Quaternion, Past, Future, UnknownVehicle };
// Throws ConfigError naming the option for an unknown kind.
Kind kind_of(const std::string& name);

struct Options {
  std::string topic;  // measurement, estimate, attitude_setpoint, actuator
  std::string kind_name = "nan", mode_name = "realtime";  // as given (add_options)
  Kind kind = Kind::Nan;
  unsigned vehicle = 0;       // whose samples serve as templates
  unsigned unknown_id = 999;  // unknown-vehicle: the id written instead
  long steps = 10000;         // past, future: how far the step moves
  int count = 20;             // samples written
  double period_s = 0.05;     // between two [s]
  bool lockstep = false;      // the run's mode (its QoS profiles)
  double timeout_s = 10.0;    // for the first template [s]
};

// The options of `quadctl inject`; `resolve` turns the names into kind and mode (throws
// ConfigError naming an unknown one).
void add_options(CLI::App* inj, Options& o);
void resolve(Options& o, double timeout_s);

// Makes `m` bad in the way `kind` says; throws ConfigError when the topic's type cannot be
// (no quaternion; a step not above `steps` for past).
void spoil(quad_msgs::Measurement& m, const Options& o);
void spoil(quad_msgs::Estimate& m, const Options& o);
void spoil(quad_msgs::AttitudeSetpoint& m, const Options& o);
void spoil(quad_msgs::Actuator& m, const Options& o);

// Runs the injection on a participant of the target's domain in its run's partition ("*":
// every run's); returns the exit code.
int run(const Options& o, const quadctl::Target& target);

}  // namespace quad::inject
