#include "quad/monitor/mcap_recording.h"

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cmath>
#include <stdexcept>

#include "QuadPubSubTypes.h"
#include "quad/dds/codec.h"
#include "quad/dds/topics.h"
#include "quad/msgs/idl_text.h"

namespace quad::dds {

std::uint64_t mcap_time(double seconds) {
  return seconds > 0.0 ? static_cast<std::uint64_t>(std::llround(seconds * 1e9)) : 0;
}

McapRecording::McapRecording(const std::filesystem::path& path, const mcap::WriterOptions& options,
                             const mcap::Metadata& run)
    : writer_(path, options),
      cdr_(std::make_unique<eprosima::fastrtps::rtps::SerializedPayload_t>()) {
  writer_.add_metadata("run", run);
}

McapRecording::~McapRecording() = default;

std::uint16_t McapRecording::channel(const std::string& topic, const std::string& type,
                                     const std::string& encoding, const mcap::Metadata& metadata) {
  if (type.empty()) return channel(topic, {"", "", ""}, encoding, metadata);  // JSON lines
  return channel(topic, {type, "omgidl", quad_msgs::idl_text()}, encoding, metadata);
}

std::uint16_t McapRecording::channel(const std::string& topic, const Schema& schema,
                                     const std::string& encoding, const mcap::Metadata& metadata) {
  const auto known = channels_.find(topic);
  if (known != channels_.end()) return known->second;
  std::uint16_t schema_id = 0;  // none
  if (!schema.name.empty()) {
    auto s = schemas_.find(schema.name);
    if (s == schemas_.end())
      s = schemas_
              .emplace(schema.name, writer_.add_schema(schema.name, schema.encoding, schema.text))
              .first;
    schema_id = s->second;
  }
  const std::uint16_t id = writer_.add_channel(schema_id, topic, encoding, metadata);
  if (tap_) {
    if (schema.name.empty())  // Foxglove wants a schema: any JSON object
      tap_->channel(id, {topic, encoding, "quad.Event", "jsonschema", R"({"type": "object"})"});
    else
      tap_->channel(id, {topic, encoding, schema.name, schema.encoding, schema.text});
  }
  return channels_.emplace(topic, id).first->second;
}

namespace {

// Calls f(bytes, size) with the sample's CDR as DDS sends it (encapsulation header first),
// serialized by the type's own support into `payload` (grown when the sample needs more).
template <typename PubSub, typename Msg, typename F>
void with_cdr(eprosima::fastrtps::rtps::SerializedPayload_t& payload, const Msg& m,
              const char* type, F&& f) {
  static PubSub support;  // one per type: it keeps nothing of a sample
  // The type support takes a mutable pointer; it only reads the sample.
  void* data = const_cast<Msg*>(&m);
  payload.reserve(support.getSerializedSizeProvider(data)());
  payload.length = 0;
  payload.pos = 0;
  if (!support.serialize(data, &payload))
    throw std::runtime_error(std::string("cannot serialise a ") + type);
  f(payload.data, static_cast<std::size_t>(payload.length));
}

}  // namespace

template <typename PubSub, typename Msg>
void McapRecording::put(const std::string& topic, const char* type, const Msg& m,
                        std::uint64_t log_time, std::uint64_t publish_time,
                        const mcap::Metadata& metadata) {
  const std::uint16_t ch = channel(topic, type, "cdr", metadata);
  with_cdr<PubSub>(*cdr_, m, type, [&](const std::uint8_t* data, std::size_t size) {
    writer_.write(ch, log_time, publish_time, data, size);
    tapped(ch, log_time, data, size);
  });
}

template <typename PubSub, typename Msg>
void McapRecording::put_vehicle(const char* topic, const char* type, const Msg& m,
                                std::uint64_t log_time, std::uint64_t publish_time,
                                const std::vector<std::uint8_t>* cdr) {
  const unsigned vehicle = m.vehicle_id();
  auto it = vehicle_channels_.find({vehicle, topic});
  if (it == vehicle_channels_.end()) {
    const std::string id = std::to_string(vehicle);
    const std::uint16_t ch =
        channel("/vehicle_" + id + "/" + topic, type, "cdr", {{"vehicle_id", id}});
    it = vehicle_channels_.emplace(std::make_pair(vehicle, topic), ch).first;
  }
  const auto out = [&](const std::uint8_t* data, std::size_t size) {
    writer_.write(it->second, log_time, publish_time, data, size);
    tapped(it->second, log_time, data, size);
  };
  if (cdr)
    out(cdr->data(), cdr->size());
  else
    with_cdr<PubSub>(*cdr_, m, type, out);
}

void McapRecording::write(const quad_msgs::Measurement& m, std::uint64_t log_time,
                          std::uint64_t publish_time, const std::vector<std::uint8_t>* cdr) {
  put_vehicle<quad_msgs::MeasurementPubSubType>(topics::kMeasurement, "quad_msgs::Measurement", m,
                                                log_time, publish_time, cdr);
}
void McapRecording::write(const quad_msgs::Truth& m, std::uint64_t log_time,
                          std::uint64_t publish_time, const std::vector<std::uint8_t>* cdr) {
  put_vehicle<quad_msgs::TruthPubSubType>(topics::kTruth, "quad_msgs::Truth", m, log_time,
                                          publish_time, cdr);
}
void McapRecording::write(const quad_msgs::Estimate& m, std::uint64_t log_time,
                          std::uint64_t publish_time, const std::vector<std::uint8_t>* cdr) {
  put_vehicle<quad_msgs::EstimatePubSubType>(topics::kEstimate, "quad_msgs::Estimate", m, log_time,
                                             publish_time, cdr);
}
void McapRecording::write(const quad_msgs::AttitudeSetpoint& m, std::uint64_t log_time,
                          std::uint64_t publish_time, const std::vector<std::uint8_t>* cdr) {
  put_vehicle<quad_msgs::AttitudeSetpointPubSubType>(
      topics::kAttitudeSetpoint, "quad_msgs::AttitudeSetpoint", m, log_time, publish_time, cdr);
}
void McapRecording::write(const quad_msgs::Actuator& m, std::uint64_t log_time,
                          std::uint64_t publish_time, const std::vector<std::uint8_t>* cdr) {
  put_vehicle<quad_msgs::ActuatorPubSubType>(topics::kActuator, "quad_msgs::Actuator", m, log_time,
                                             publish_time, cdr);
}

void McapRecording::write(const quad_msgs::LinkReport& m, std::uint64_t log_time) {
  put<quad_msgs::LinkReportPubSubType>("/links", "quad_msgs::LinkReport", m, log_time, log_time);
}
void McapRecording::write(const quad_msgs::FaultTable& m, std::uint64_t log_time) {
  put<quad_msgs::FaultTablePubSubType>("/faults", "quad_msgs::FaultTable", m, log_time, log_time);
}
void McapRecording::write(const quad_msgs::PlantStatus& m, std::uint64_t log_time) {
  put<quad_msgs::PlantStatusPubSubType>("/plant_status", "quad_msgs::PlantStatus", m, log_time,
                                        log_time);
}
void McapRecording::write(const quad_msgs::ProcessReady& m, std::uint64_t log_time) {
  put<quad_msgs::ProcessReadyPubSubType>("/process_ready", "quad_msgs::ProcessReady", m, log_time,
                                         log_time);
}

void McapRecording::write_event(const std::string& json, std::uint64_t log_time) {
  const std::uint16_t ch = channel("/events", "", "json", {});
  const auto* data = reinterpret_cast<const std::uint8_t*>(json.data());
  writer_.write(ch, log_time, log_time, data, json.size());
  tapped(ch, log_time, data, json.size());
}

void McapRecording::write_json(const std::string& topic, const Schema& schema,
                               const std::string& json, std::uint64_t log_time,
                               const std::string& standing) {
  const std::uint16_t ch = channel(topic, schema, "json", {});
  const auto* data = reinterpret_cast<const std::uint8_t*>(json.data());
  writer_.write(ch, log_time, log_time, data, json.size());
  tapped(ch, log_time, data, json.size(), standing);
}

void McapRecording::write_step(unsigned id, const VehicleSample& s) {
  const Stamp stamp{id, s.step, s.t};
  const std::uint64_t t = mcap_time(s.t);
  write(to_measurement(stamp, s.measurement.x, s.measurement.fresh), t, t);
  write(to_truth(stamp, s.truth, s.plant), t, t);
  write(to_estimate(stamp, s.estimate), t, t);
  write(to_setpoint(stamp, s.setpoint, s.reference), t, t);
  write(to_actuator(stamp, s.setpoint.thrust, s.actuator), t, t);
}

void McapRecording::flush_if_due(long long now_ns, long long max_age_ns) {
  if (writer_.open_chunk_bytes() == 0) {
    chunk_opened_ns_ = -1;
  } else if (chunk_opened_ns_ < 0) {
    chunk_opened_ns_ = now_ns;  // first seen open now: its age counts from here
  } else if (now_ns - chunk_opened_ns_ >= max_age_ns) {
    flush();
  }
}

void McapRecording::flush() {
  writer_.flush();
  chunk_opened_ns_ = -1;
}

}  // namespace quad::dds
