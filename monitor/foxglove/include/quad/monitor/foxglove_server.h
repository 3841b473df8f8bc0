// A Foxglove WebSocket server (protocol foxglove.websocket.v1: docs/spec.md of
// foxglove/ws-protocol): Foxglove Studio and Lichtblick connect to it and see the channels it
// advertises. The recorder advertises the channels of its run.mcap, as they appear, and
// publishes each message it records (quad/monitor/mcap_recording.h's Tap), so a client sees
// the recording's channels, schemas and CDR bytes live.
//
// What it speaks: serverInfo (capabilities: "time" when the run's clock is simulated),
// advertise on connection and for each new channel, subscribe/unsubscribe, message data
// (opcode 0x01) for subscribed channels only, time (0x02), status (level 0/1/2) for the run's
// events and for a client's bad request (bad JSON, an unknown op, an unknown channel or
// subscription, a binary frame: this server takes no client data). A frame over 64 KiB
// closes the connection (1009).
//
// Never in the recorder's way: publish(), time() and status() copy what they are given into
// an outbox (bounded by `outbox_bytes`) and return; the server's own thread (Boost.Asio
// through websocketpp, at nice 10: below the recorder's) frames each message once per
// subscription id and queues it to the clients subscribed. Each client's queue is bounded by
// `client_queue_bytes`: a client that does not read loses its messages beyond it (counted:
// dropped; the outbox's overflow: behind), the others and the recorder go on. Every method is
// thread-safe.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

namespace quad::monitor {

struct FoxgloveChannel {
  std::string topic;            // "/vehicle_0/truth"
  std::string encoding;         // "cdr", "json"
  std::string schema_name;      // "quad_msgs::Truth"
  std::string schema_encoding;  // "omgidl", "jsonschema"
  std::string schema;           // its text
};

class FoxgloveServer {
 public:
  struct Options {
    std::string bind = "127.0.0.1";
    int port = 0;                 // 0: any free port (port() says which)
    bool simulated_time = false;  // lock-step: the "time" capability, time frames
    std::size_t client_queue_bytes = 8u << 20;
    std::size_t outbox_bytes = 32u << 20;  // what the callers hand the server's thread
    std::string name = "quad-dds";         // serverInfo's name
    std::string session;                   // serverInfo's sessionId (the run id)
  };
  // Listens at once (throws std::runtime_error naming the address when it cannot).
  explicit FoxgloveServer(const Options& o);
  ~FoxgloveServer();
  FoxgloveServer(const FoxgloveServer&) = delete;
  FoxgloveServer& operator=(const FoxgloveServer&) = delete;

  int port() const;
  // A channel under `id` (unique, kept for good): advertised to every client now and later.
  void advertise(std::uint32_t id, const FoxgloveChannel& c);
  // Whether a client subscribes to channel `id` now (a cheap check before serialising).
  bool wanted(std::uint32_t id) const;
  // A message on channel `id` at `log_time_ns`, to each client subscribed to it. With a
  // `standing` key it also stands, until the next of its channel and key: a client that
  // subscribes later gets the channel's standing messages first (the 3D scene's entities,
  // sent once per vehicle and change).
  void publish(std::uint32_t id, std::uint64_t log_time_ns, const std::uint8_t* data,
               std::size_t size, const std::string& standing = {});
  // The run's time (simulated time only): a time frame to every client.
  void time(std::uint64_t ns);
  // A status message to every client: level 0 info, 1 warning, 2 error.
  void status(int level, const std::string& message);

  struct Counts {
    long clients = 0;       // connected now
    long connections = 0;   // ever
    long sent = 0;          // message frames queued to clients
    long dropped = 0;       // message frames a full client queue did not take
    long behind = 0;        // messages the full outbox did not take (the server's thread behind)
    long bad_requests = 0;  // client frames refused with an error status
  };
  Counts counts() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace quad::monitor
