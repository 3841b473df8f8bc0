// The recorder's link from run.mcap to its Foxglove server: every channel the recording adds
// is advertised under its MCAP channel id, every message of a channel a client subscribes to
// is published with its log time; the event log's lines (/events) also go out as status
// messages; in lock-step the recording's log time (simulated) is the server's time.
#pragma once

#include <string>

#include "quad/monitor/foxglove_server.h"
#include "quad/monitor/mcap_recording.h"

namespace quad {

class FoxgloveTap : public dds::McapRecording::Tap {
 public:
  FoxgloveTap(monitor::FoxgloveServer& server, bool simulated_time)
      : server_(server), simulated_(simulated_time) {}
  void channel(std::uint16_t id, const dds::McapRecording::ChannelInfo& c) override {
    if (c.topic == "/events") events_ = id;
    server_.advertise(id,
                      {c.topic, c.message_encoding, c.schema_name, c.schema_encoding, c.schema});
  }
  // The events always (for the status messages), the rest when a client subscribes.
  bool wants(std::uint16_t id) const override { return id == events_ || server_.wanted(id); }
  void message(std::uint16_t id, std::uint64_t log_time, const std::uint8_t* data, std::size_t size,
               const std::string& standing) override {
    if (simulated_ && log_time >= next_time_) {  // Foxglove's clock, every 10 ms of the run
      server_.time(log_time);
      next_time_ = log_time + 10'000'000;
    }
    if (id == events_) status(data, size);
    server_.publish(id, log_time, data, size, standing);
  }

 private:
  // An event line {"event", "topic", ...} as a status message: a warning for the ones that
  // say something went wrong, else info.
  void status(const std::uint8_t* data, std::size_t size);
  monitor::FoxgloveServer& server_;
  bool simulated_;
  std::uint64_t next_time_ = 0;
  std::uint16_t events_ = 0xffff;
};

}  // namespace quad
