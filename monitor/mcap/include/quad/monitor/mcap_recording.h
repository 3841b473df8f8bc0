// A run recorded as MCAP (quad/monitor/mcap_writer.h) in the project's terms. Every message is
// the CDR of its idl/Quad.idl type exactly as DDS puts it on the wire (the 4-byte encapsulation
// header, then XCDR1 little-endian); its schema has encoding "omgidl", the whole IDL text, and
// is named by the type ("quad_msgs::Truth", ...). Channels:
//   /vehicle_<id>/<topic>  per vehicle, each loop topic and truth (topics.h's names), with the
//                          channel metadata vehicle_id;
//   /links, /faults, /plant_status, /process_ready: the run's control topics, as they came;
//   /events                the event log's lines (JSON, no schema);
//   JSON channels with a JSON Schema (write_json): the 3D scene (quad/monitor/fleet_scene.h).
// A channel is added with its first message. Times are the caller's (docs/operations.md,
// "Recordings": simulation time in the reference runner and in lock-step, receive time in
// real time).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "Quad.h"
#include "quad/loop/vehicle_loop.h"
#include "quad/monitor/mcap_writer.h"

namespace eprosima::fastrtps::rtps {
struct SerializedPayload_t;
}

namespace quad::dds {

class McapRecording {
 public:
  // What is written, as it is written (the Foxglove server streams the recording's channels:
  // quad/monitor/foxglove_server.h): each channel when it is added, then the messages of the
  // channels the tap wants, with their log time and bytes, and those that stand until the next
  // of their key (write_json's `standing`) whether wanted or not. Called on the writer's thread.
  struct ChannelInfo {
    std::string topic, message_encoding, schema_name, schema_encoding, schema;
  };
  class Tap {
   public:
    virtual ~Tap() = default;
    virtual void channel(std::uint16_t id, const ChannelInfo& c) = 0;
    virtual bool wants(std::uint16_t id) const = 0;
    virtual void message(std::uint16_t id, std::uint64_t log_time, const std::uint8_t* data,
                         std::size_t size, const std::string& standing) = 0;
  };

  // Creates `path` (RecordingWriteError naming it when it cannot) with `run` as the metadata
  // record "run" (e.g. scenario, mode, dt, what the log time is).
  McapRecording(const std::filesystem::path& path, const mcap::WriterOptions& options,
                const mcap::Metadata& run);
  ~McapRecording();

  // A vehicle's sample on its loop topic (or truth), on /vehicle_<id>/<topic>; times in ns.
  // `cdr`: the sample's message as DDS would send it alone (quad/dds/batch_cdr.h), written as
  // it is; none: serialized here.
  void write(const quad_msgs::Measurement& m, std::uint64_t log_time, std::uint64_t publish_time,
             const std::vector<std::uint8_t>* cdr = nullptr);
  void write(const quad_msgs::Truth& m, std::uint64_t log_time, std::uint64_t publish_time,
             const std::vector<std::uint8_t>* cdr = nullptr);
  void write(const quad_msgs::Estimate& m, std::uint64_t log_time, std::uint64_t publish_time,
             const std::vector<std::uint8_t>* cdr = nullptr);
  void write(const quad_msgs::AttitudeSetpoint& m, std::uint64_t log_time,
             std::uint64_t publish_time, const std::vector<std::uint8_t>* cdr = nullptr);
  void write(const quad_msgs::Actuator& m, std::uint64_t log_time, std::uint64_t publish_time,
             const std::vector<std::uint8_t>* cdr = nullptr);
  // A control topic's sample, on its channel.
  void write(const quad_msgs::LinkReport& m, std::uint64_t log_time);
  void write(const quad_msgs::FaultTable& m, std::uint64_t log_time);
  void write(const quad_msgs::PlantStatus& m, std::uint64_t log_time);
  void write(const quad_msgs::ProcessReady& m, std::uint64_t log_time);
  // One line of the event log (a JSON object) on /events.
  void write_event(const std::string& json, std::uint64_t log_time);
  // A JSON message on `topic`, whose channel has `schema` (added with its first message);
  // `standing`: the key it stands for on the tap until the next of that key ("": none).
  struct Schema {
    std::string name, encoding, text;  // e.g. "foxglove.SceneUpdate", "jsonschema", its text
  };
  void write_json(const std::string& topic, const Schema& schema, const std::string& json,
                  std::uint64_t log_time, const std::string& standing = {});

  // The five messages of one step of the reference runner's vehicle `id`, logged and
  // published at the step's simulation time t (the send stamps stay 0: nothing was sent).
  void write_step(unsigned id, const VehicleSample& s);

  // Writes the open chunk if its first message is older than `max_age_ns` on the steady
  // clock (the recorder calls it on its flush tick, as it does the CSVs').
  void flush_if_due(long long now_ns, long long max_age_ns);
  void flush();
  void close() { writer_.close(); }
  // The tap (none: nullptr); set before the first write.
  void set_tap(Tap* tap) { tap_ = tap; }
  const mcap::Writer& writer() const { return writer_; }

 private:
  template <typename PubSub, typename Msg>
  void put(const std::string& topic, const char* type, const Msg& m, std::uint64_t log_time,
           std::uint64_t publish_time, const mcap::Metadata& metadata = {});
  template <typename PubSub, typename Msg>
  void put_vehicle(const char* topic, const char* type, const Msg& m, std::uint64_t log_time,
                   std::uint64_t publish_time, const std::vector<std::uint8_t>* cdr);
  std::uint16_t channel(const std::string& topic, const std::string& type,
                        const std::string& encoding, const mcap::Metadata& metadata);
  std::uint16_t channel(const std::string& topic, const Schema& schema, const std::string& encoding,
                        const mcap::Metadata& metadata);

  mcap::Writer writer_;
  std::map<std::string, std::uint16_t> schemas_;   // type name -> schema id
  std::map<std::string, std::uint16_t> channels_;  // topic -> channel id
  // (vehicle, topic name) -> channel id: the per-message lookup, without building the name.
  std::map<std::pair<unsigned, const char*>, std::uint16_t> vehicle_channels_;
  long long chunk_opened_ns_ = -1;  // steady time of the open chunk's first message
  Tap* tap_ = nullptr;
  void tapped(std::uint16_t ch, std::uint64_t log_time, const std::uint8_t* data, std::size_t size,
              const std::string& standing = {}) {
    if (tap_ && (!standing.empty() || tap_->wants(ch)))
      tap_->message(ch, log_time, data, size, standing);
  }
  // Where each message is serialized: one buffer, grown to the largest (a buffer and a type
  // support per message were a third of the recorder's allocations at 256 vehicles).
  std::unique_ptr<eprosima::fastrtps::rtps::SerializedPayload_t> cdr_;
};

// A time in seconds as the nanoseconds of an MCAP log time (rounded; negative: 0).
std::uint64_t mcap_time(double seconds);

}  // namespace quad::dds
