#include "inject.h"

#include <chrono>
#include <iostream>
#include <limits>
#include <set>
#include <thread>

#include "QuadPubSubTypes.h"
#include "quad/cli/cli.h"
#include "quad/dds/node.h"
#include "quad/dds/topics.h"
#include "quad/runtime/service.h"

namespace quad::inject {
namespace {

using dds::ConfigError;
namespace fdds = eprosima::fastdds::dds;

template <typename Msg>
void spoil_common(Msg& m, double& first_number, std::array<double, 4>* q, const Options& o) {
  switch (o.kind) {
    case Kind::Nan:
      first_number = std::numeric_limits<double>::quiet_NaN();
      break;
    case Kind::Inf:
      first_number = std::numeric_limits<double>::infinity();
      break;
    case Kind::Quaternion:
      if (!q)
        throw ConfigError("--kind quaternion: topic '" + o.topic +
                          "' has no quaternion (measurement, attitude_setpoint)");
      for (double& c : *q) c *= 1.5;
      break;
    case Kind::Past: {
      const auto k = m.header().step();
      if (k <= static_cast<unsigned long long>(o.steps))
        throw ConfigError("--kind past: the flight is at step " + std::to_string(k) +
                          ", not above --steps " + std::to_string(o.steps) +
                          " (wait, or fewer steps)");
      m.header().step(k - static_cast<unsigned long long>(o.steps));
      break;
    }
    case Kind::Future:
      m.header().step(m.header().step() + static_cast<unsigned long long>(o.steps));
      break;
    case Kind::UnknownVehicle:
      m.vehicle_id(o.unknown_id);
      break;
  }
}

template <typename Msg, typename PubSubType>
int inject(dds::Node& node, const Options& o, const std::string& topic_class) {
  const Mode mode = o.lockstep ? Mode::Lockstep : Mode::Realtime;
  auto reader = node.reader<Msg, PubSubType>(o.topic, dds::profile(mode, topic_class, false));
  // The loop's readers request a deadline (a few control periods, real time); a writer must
  // offer one as short or shorter to match them: 1 ms, shorter than any scenario's.
  auto writer = node.writer<Msg, PubSubType>(o.topic, dds::profile(mode, topic_class, true),
                                             o.lockstep ? 0.0 : 1e-3);
  // A sample written before a reader matched never reaches it: wait until the writer's matches
  // have not changed for a second (discovery of a new participant takes some 100 ms).
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  int matched = -1;
  double matched_since = 0.0;
  while (writer.status().matched < 1 || elapsed() - matched_since < 1.0) {
    if (writer.status().matched != matched) {
      matched = writer.status().matched;
      matched_since = elapsed();
    }
    if (elapsed() > o.timeout_s) {
      std::cerr << "quadctl inject: no reader of '" << o.topic << "' matched within " << o.timeout_s
                << " s (is a fleet flying on this domain and mode?)\n";
      return code(Exit::Failed);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  Msg latest;
  bool have = false;
  int written = 0;
  // This process's reader hears its own writer too: its own bad samples (known by their send
  // stamps) are no template.
  std::set<long long> own_stamps;
  while (written < o.count) {
    reader.take_each([&](const Msg& m) {
      if (m.vehicle_id() == o.vehicle && own_stamps.count(m.header().send_time_ns()) == 0) {
        latest = m;
        have = true;
      }
    });
    if (!have) {
      if (elapsed() > o.timeout_s) {
        std::cerr << "quadctl inject: no '" << o.topic << "' sample of vehicle " << o.vehicle
                  << " within " << o.timeout_s
                  << " s (is a fleet flying on this domain and mode?)\n";
        return code(Exit::Failed);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
      continue;
    }
    Msg bad = latest;
    spoil(bad, o);
    bad.header().send_time_ns(node.clock().now_ns());  // its own: the writer keeps it
    own_stamps.insert(bad.header().send_time_ns());
    writer.write(bad);
    writer.flush();  // one sample set (sample_set.h) per bad sample
    ++written;
    std::this_thread::sleep_for(std::chrono::duration<double>(o.period_s));
  }
  // Leave as a well-behaved writer does: its instance (its own sample set's) disposed, so
  // that readers stop expecting it by its deadline.
  writer.retire();
  std::cout << "quadctl inject: wrote " << written << " '" << o.topic << "' sample(s) of vehicle "
            << o.vehicle << " to " << writer.status().matched << " reader(s)"
            << " with "
            << (o.kind == Kind::UnknownVehicle ? "an unknown vehicle id" : "a bad field") << "\n";
  return code(Exit::Ok);
}

}  // namespace

Kind kind_of(const std::string& name) {
  if (name == "nan") return Kind::Nan;
  if (name == "inf") return Kind::Inf;
  if (name == "quaternion") return Kind::Quaternion;
  if (name == "past") return Kind::Past;
  if (name == "future") return Kind::Future;
  if (name == "unknown-vehicle") return Kind::UnknownVehicle;
  throw ConfigError("--kind '" + name +
                    "': one of nan, inf, quaternion, past, future, unknown-vehicle");
}

void spoil(quad_msgs::Measurement& m, const Options& o) {
  spoil_common(m, m.p_W()[0], &m.q_WB(), o);
}
void spoil(quad_msgs::Estimate& m, const Options& o) {
  spoil_common(m, m.p_hat_W()[0], nullptr, o);
}
void spoil(quad_msgs::AttitudeSetpoint& m, const Options& o) {
  spoil_common(m, m.thrust(), &m.q_d(), o);
}
void spoil(quad_msgs::Actuator& m, const Options& o) {
  spoil_common(m, m.thrust(), nullptr, o);
  m.strength(m.strength() + 1);  // stronger than its writer: owner at once, were it accepted
}

int run(const Options& o, const quadctl::Target& target) {
  if (o.kind == Kind::Quaternion && o.topic != dds::topics::kMeasurement &&
      o.topic != dds::topics::kAttitudeSetpoint)
    throw ConfigError("--kind quaternion: topic '" + o.topic +
                      "' has no quaternion (measurement, attitude_setpoint)");
  dds::Node node(quadctl::tool_node_options("quadctl-inject", target));
  namespace t = dds::topics;
  if (o.topic == t::kMeasurement)
    return inject<quad_msgs::Measurement, quad_msgs::MeasurementPubSubType>(node, o, "loop");
  if (o.topic == t::kEstimate)
    return inject<quad_msgs::Estimate, quad_msgs::EstimatePubSubType>(node, o, "loop");
  if (o.topic == t::kAttitudeSetpoint)
    return inject<quad_msgs::AttitudeSetpoint, quad_msgs::AttitudeSetpointPubSubType>(node, o,
                                                                                      "loop");
  if (o.topic == t::kActuator)
    return inject<quad_msgs::Actuator, quad_msgs::ActuatorPubSubType>(node, o, "actuator");
  throw ConfigError("--topic '" + o.topic +
                    "': one of measurement, estimate, attitude_setpoint, actuator");
}

void add_options(CLI::App* inj, Options& o) {
  inj->add_option("--topic", o.topic, "measurement, estimate, attitude_setpoint or actuator")
      ->required()
      ->check(CLI::IsMember({"measurement", "estimate", "attitude_setpoint", "actuator"}));
  inj->add_option("--kind", o.kind_name,
                  "nan, inf (first number of the sample), quaternion (norm 1.5), past, future "
                  "(step moved by --steps), unknown-vehicle (id --as-vehicle)")
      ->check(CLI::IsMember({"nan", "inf", "quaternion", "past", "future", "unknown-vehicle"}))
      ->capture_default_str();
  inj->add_option("--vehicle", o.vehicle, "the vehicle whose samples are copied")
      ->capture_default_str();
  inj->add_option("--as-vehicle", o.unknown_id, "unknown-vehicle: the id written instead")
      ->capture_default_str();
  inj->add_option("--steps", o.steps, "past, future: steps the step number moves")
      ->check(CLI::Range(1L, 1000000000L))
      ->capture_default_str();
  inj->add_option("--count", o.count, "samples written")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  inj->add_option("--period", o.period_s, "seconds between two")
      ->check(quad::cli::range(0.0, 10.0))
      ->capture_default_str();
  inj->add_option("--mode", o.mode_name, "the run's mode (its QoS profiles): realtime or lockstep")
      ->check(CLI::IsMember({"realtime", "lockstep"}))
      ->capture_default_str();
}

void resolve(Options& o, double timeout_s) {
  o.kind = kind_of(o.kind_name);
  o.lockstep = o.mode_name == "lockstep";
  o.timeout_s = timeout_s;
}

}  // namespace quad::inject
