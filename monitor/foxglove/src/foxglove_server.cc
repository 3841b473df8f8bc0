#include "quad/monitor/foxglove_server.h"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <future>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <thread>
#include <vector>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include "frames.h"

namespace quad::monitor {
namespace {

using Server = websocketpp::server<websocketpp::config::asio>;
using Handle = websocketpp::connection_hdl;
constexpr const char* kSubprotocol = "foxglove.websocket.v1";
constexpr std::size_t kMaxClientFrame = 64 * 1024;

nlohmann::json channel_json(std::uint32_t id, const FoxgloveChannel& c) {
  return {{"id", id},
          {"topic", c.topic},
          {"encoding", c.encoding},
          {"schemaName", c.schema_name},
          {"schemaEncoding", c.schema_encoding},
          {"schema", c.schema}};
}

}  // namespace

struct FoxgloveServer::Impl {
  struct Client {
    Server::connection_ptr con;
    std::map<std::uint32_t, std::uint32_t> by_subscription;  // subscription id -> channel
    std::map<std::uint32_t, std::uint32_t> by_channel;       // channel -> subscription id
  };

  Options options;
  Server server;
  std::thread thread;
  std::promise<void> ran;  // set when server.run() returned
  int port = 0;
  mutable std::mutex mutex;                       // everything below
  std::map<std::uint32_t, std::string> channels;  // id -> its advertise entry (JSON text)
  std::map<Handle, Client, std::owner_less<Handle>> clients;
  // channel -> clients subscribed, read by wanted() without the lock (MCAP ids: 16 bits)
  static constexpr std::uint32_t kChannels = 1u << 16;
  std::unique_ptr<std::atomic<int>[]> subscribers { new std::atomic<int>[ kChannels ]() };
  // channel -> key -> (log time, bytes): its standing messages
  std::map<std::uint32_t, std::map<std::string, std::pair<std::uint64_t, std::string>>> standing;
  Counts counts;

  // What publish(), time() and status() hand the server's thread, in order.
  struct Item {
    enum class Kind { Message, Time, Status, Advertise } kind;
    std::uint32_t channel = 0;
    std::uint64_t t = 0;
    std::string bytes;     // the message, the status text, or the channel's advertise entry
    std::string standing;  // its key, if it stands
    int level = 0;
  };
  std::mutex out_mutex;  // the outbox
  std::vector<Item> outbox;
  std::size_t outbox_bytes = 0;
  bool drain_posted = false;
  long outbox_dropped = 0;

  void enqueue(Item item) {
    std::lock_guard<std::mutex> lock(out_mutex);
    const bool droppable = item.kind == Item::Kind::Message || item.kind == Item::Kind::Time;
    if (droppable && outbox_bytes + item.bytes.size() > options.outbox_bytes) {
      ++outbox_dropped;  // the server's thread is behind: the newest message gives way
      return;
    }
    outbox_bytes += item.bytes.size();
    outbox.push_back(std::move(item));
    if (drain_posted) return;
    drain_posted = true;
    server.get_io_service().post([this] { drain(); });
  }
  // On the server's thread: everything enqueued so far, to the clients.
  void drain() {
    std::vector<Item> items;
    {
      std::lock_guard<std::mutex> lock(out_mutex);
      items.swap(outbox);
      outbox_bytes = 0;
      drain_posted = false;
    }
    std::lock_guard<std::mutex> lock(mutex);
    for (Item& it : items) {
      if (it.kind == Item::Kind::Message) {
        if (!it.standing.empty()) standing[it.channel][it.standing] = {it.t, it.bytes};
        fan_out(it.channel, it.t, it.bytes);
      } else if (it.kind == Item::Kind::Advertise) {
        const std::string ad = advertise_text({&it.bytes});
        channels[it.channel] = std::move(it.bytes);
        for (auto& [h, c] : clients) send(c, ad, websocketpp::frame::opcode::text);
      } else if (it.kind == Item::Kind::Time) {
        const std::string frame = frames::time_frame(it.t);
        for (auto& [h, c] : clients) send(c, frame, websocketpp::frame::opcode::binary);
      } else {
        const nlohmann::json j = {{"op", "status"}, {"level", it.level}, {"message", it.bytes}};
        for (auto& [h, c] : clients) send_text(c, j);
      }
    }
  }
  // A prepared message frame of subscription `sub`: header and payload made once, sent as
  // they are to every client whose subscription to the channel has that id.
  Server::message_ptr prepared(Client& c, std::uint32_t sub, std::uint64_t t,
                               const std::string& bytes) {
    Server::message_ptr m = c.con->get_message(websocketpp::frame::opcode::binary, 0);
    std::string payload = frames::message_prefix(sub, t);
    payload += bytes;
    m->set_header(frames::binary_frame_header(payload.size()));
    m->set_payload(std::move(payload));
    m->set_prepared(true);
    return m;
  }
  void send_prepared(Client& c, const Server::message_ptr& m) {
    if (c.con->get_buffered_amount() > options.client_queue_bytes || c.con->send(m))
      ++counts.dropped;
    else
      ++counts.sent;
  }
  void fan_out(std::uint32_t channel, std::uint64_t t, const std::string& bytes) {
    std::map<std::uint32_t, Server::message_ptr> by_subscription;
    for (auto& [h, c] : clients) {
      const auto sub = c.by_channel.find(channel);
      if (sub == c.by_channel.end()) continue;
      Server::message_ptr& m = by_subscription[sub->second];
      if (!m) m = prepared(c, sub->second, t, bytes);
      send_prepared(c, m);
    }
  }

  // {"op": "advertise", "channels": [the entries]}, joined as text (each entry made once).
  static std::string advertise_text(const std::vector<const std::string*>& entries) {
    std::string out = R"({"op":"advertise","channels":[)";
    for (std::size_t i = 0; i < entries.size(); ++i) {
      if (i > 0) out += ',';
      out += *entries[i];
    }
    return out + "]}";
  }
  // Sends `text` to one client; false when its queue is full (the frame is dropped).
  bool send(Client& c, const std::string& frame, websocketpp::frame::opcode::value op) {
    if (c.con->get_buffered_amount() > options.client_queue_bytes) return false;
    return !c.con->send(frame, op);
  }
  void send_text(Client& c, const nlohmann::json& j) {
    send(c, j.dump(), websocketpp::frame::opcode::text);
  }
  void error(Client& c, const std::string& message) {
    ++counts.bad_requests;
    send_text(c, {{"op", "status"}, {"level", 2}, {"message", message}});
  }

  void on_open(Handle h) {
    std::lock_guard<std::mutex> lock(mutex);
    Client& c = clients[h];
    c.con = server.get_con_from_hdl(h);
    ++counts.connections;
    nlohmann::json info = {{"op", "serverInfo"},
                           {"name", options.name},
                           {"capabilities", nlohmann::json::array()},
                           {"metadata", nlohmann::json::object()},
                           {"sessionId", options.session}};
    if (options.simulated_time) info["capabilities"].push_back("time");
    send_text(c, info);
    std::vector<const std::string*> all;
    for (const auto& [id, entry] : channels) all.push_back(&entry);
    send(c, advertise_text(all), websocketpp::frame::opcode::text);
  }
  void on_close(Handle h) {
    std::lock_guard<std::mutex> lock(mutex);
    const auto it = clients.find(h);
    if (it == clients.end()) return;
    for (const auto& [channel, sub] : it->second.by_channel) --subscribers[channel];
    clients.erase(it);
  }
  void on_message(Handle h, const Server::message_ptr& msg) {
    std::lock_guard<std::mutex> lock(mutex);
    const auto it = clients.find(h);
    if (it == clients.end()) return;
    Client& c = it->second;
    if (msg->get_opcode() != websocketpp::frame::opcode::text)
      return error(c, "binary frames are not taken: this server has no clientPublish");
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(msg->get_payload());
    } catch (const nlohmann::json::exception& e) {
      return error(c, std::string("not JSON: ") + e.what());
    }
    const std::string op = j.is_object() ? j.value("op", "") : "";
    try {
      if (op == "subscribe") {
        for (const auto& s : j.at("subscriptions")) {
          const auto sub = s.at("id").get<std::uint32_t>();
          const auto ch = s.at("channelId").get<std::uint32_t>();
          if (!channels.count(ch) || ch >= kChannels) {
            error(c, "subscribe: no channel " + std::to_string(ch));
          } else if (c.by_subscription.count(sub)) {
            error(c, "subscribe: subscription id " + std::to_string(sub) + " in use");
          } else if (c.by_channel.count(ch)) {
            error(c, "subscribe: channel " + std::to_string(ch) + " subscribed already");
          } else {
            c.by_subscription[sub] = ch;
            c.by_channel[ch] = sub;
            ++subscribers[ch];
            for (const auto& [key, m] : standing[ch])
              send_prepared(c, prepared(c, sub, m.first, m.second));
          }
        }
      } else if (op == "unsubscribe") {
        for (const auto& s : j.at("subscriptionIds")) {
          const auto sub = s.get<std::uint32_t>();
          const auto found = c.by_subscription.find(sub);
          if (found == c.by_subscription.end()) {
            error(c, "unsubscribe: no subscription " + std::to_string(sub));
            continue;
          }
          --subscribers[found->second];
          c.by_channel.erase(found->second);
          c.by_subscription.erase(found);
        }
      } else {
        error(c, "unknown op '" + op + "'");
      }
    } catch (const nlohmann::json::exception& e) {
      error(c, "op '" + op + "': " + e.what());
    }
  }
};

FoxgloveServer::FoxgloveServer(const Options& o) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.options = o;
  m.server.clear_access_channels(websocketpp::log::alevel::all);
  m.server.clear_error_channels(websocketpp::log::elevel::all);
  m.server.init_asio();
  m.server.set_reuse_addr(true);
  m.server.set_max_message_size(kMaxClientFrame);
  m.server.set_close_handshake_timeout(1000);  // [ms]: a client gone quiet holds no shutdown up
  m.server.set_validate_handler([this](Handle h) {
    const Server::connection_ptr con = impl_->server.get_con_from_hdl(h);
    for (const std::string& p : con->get_requested_subprotocols())
      if (p == kSubprotocol) {
        con->select_subprotocol(p);
        return true;
      }
    return false;  // not a Foxglove client: refused in the handshake
  });
  m.server.set_open_handler([this](Handle h) { impl_->on_open(h); });
  m.server.set_close_handler([this](Handle h) { impl_->on_close(h); });
  m.server.set_fail_handler([this](Handle h) { impl_->on_close(h); });
  m.server.set_message_handler(
      [this](Handle h, Server::message_ptr msg) { impl_->on_message(h, msg); });
  websocketpp::lib::asio::error_code bad_address;
  const auto address = websocketpp::lib::asio::ip::address::from_string(o.bind, bad_address);
  if (bad_address) throw std::runtime_error("--foxglove-bind " + o.bind + ": not an IP address");
  websocketpp::lib::error_code ec;
  m.server.listen(
      websocketpp::lib::asio::ip::tcp::endpoint(address, static_cast<unsigned short>(o.port)), ec);
  if (ec)
    throw std::runtime_error("Foxglove server: cannot listen on " + o.bind + ":" +
                             std::to_string(o.port) + ": " + ec.message());
  m.server.start_accept(ec);
  if (ec) throw std::runtime_error("Foxglove server: cannot accept: " + ec.message());
  websocketpp::lib::asio::error_code no_endpoint;
  m.port = m.server.get_local_endpoint(no_endpoint).port();
  m.thread = std::thread([this] {
    // Below the recorder's own thread: with many clients this one can take a core.
    setpriority(PRIO_PROCESS, static_cast<id_t>(::syscall(SYS_gettid)), 10);
    impl_->server.run();
    impl_->ran.set_value();
  });
}

FoxgloveServer::~FoxgloveServer() {
  Impl& m = *impl_;
  // The shutdown runs on the server's own thread (an endpoint stopped from another thread
  // while it serves crashed at teardown: zaphoyd/websocketpp#711): no new connections, every
  // client closed; run() returns once their close handshakes are done or timed out. Past 3 s
  // (a handshake never finished) the loop is stopped.
  std::future<void> ran = m.ran.get_future();
  m.server.get_io_service().post([&m] {
    websocketpp::lib::error_code ec;
    m.server.stop_listening(ec);
    std::vector<Server::connection_ptr> open;  // closed outside the lock: close() may call
    {                                          // on_close, which takes it
      std::lock_guard<std::mutex> lock(m.mutex);
      for (auto& [h, c] : m.clients) open.push_back(c.con);
    }
    for (const auto& con : open) con->close(websocketpp::close::status::going_away, "", ec);
  });
  if (ran.wait_for(std::chrono::seconds(3)) != std::future_status::ready) m.server.stop();
  if (m.thread.joinable()) m.thread.join();
}

int FoxgloveServer::port() const { return impl_->port; }

void FoxgloveServer::advertise(std::uint32_t id, const FoxgloveChannel& c) {
  if (id >= Impl::kChannels)
    throw std::invalid_argument("Foxglove server: channel id " + std::to_string(id) +
                                " beyond 16 bits");
  impl_->enqueue({Impl::Item::Kind::Advertise, id, 0, channel_json(id, c).dump(), {}, 0});
}

bool FoxgloveServer::wanted(std::uint32_t id) const {
  return id < Impl::kChannels && impl_->subscribers[id].load(std::memory_order_relaxed) > 0;
}

void FoxgloveServer::publish(std::uint32_t id, std::uint64_t log_time_ns, const std::uint8_t* data,
                             std::size_t size, const std::string& standing) {
  Impl::Item it{Impl::Item::Kind::Message,
                id,
                log_time_ns,
                std::string(reinterpret_cast<const char*>(data), size),
                standing,
                0};
  impl_->enqueue(std::move(it));
}

void FoxgloveServer::time(std::uint64_t ns) {
  if (impl_->options.simulated_time) impl_->enqueue({Impl::Item::Kind::Time, 0, ns, {}, {}, 0});
}

void FoxgloveServer::status(int level, const std::string& message) {
  impl_->enqueue({Impl::Item::Kind::Status, 0, 0, message, {}, level});
}

FoxgloveServer::Counts FoxgloveServer::counts() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Counts c = impl_->counts;
  c.clients = static_cast<long>(impl_->clients.size());
  std::lock_guard<std::mutex> out(impl_->out_mutex);
  c.behind = impl_->outbox_dropped;
  return c;
}

}  // namespace quad::monitor
