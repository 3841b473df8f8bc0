#include "quad/monitor/foxglove_server.h"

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

namespace quad::monitor {
namespace {

using Server = websocketpp::server<websocketpp::config::asio>;
using Handle = websocketpp::connection_hdl;
constexpr const char* kSubprotocol = "foxglove.websocket.v1";
constexpr std::size_t kMaxClientFrame = 64 * 1024;

void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}
void put_u64(std::string& out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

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
  mutable std::mutex mutex;  // everything below
  std::map<std::uint32_t, FoxgloveChannel> channels;
  std::map<Handle, Client, std::owner_less<Handle>> clients;
  std::map<std::uint32_t, int> subscribers;  // channel -> clients subscribed
  // channel -> key -> (log time, bytes): its standing messages
  std::map<std::uint32_t, std::map<std::string, std::pair<std::uint64_t, std::string>>> standing;
  Counts counts;

  // A message frame (opcode 0x01) of subscription `sub`.
  static void message_frame(std::string& frame, std::uint32_t sub, std::uint64_t log_time_ns,
                            const char* data, std::size_t size) {
    frame.clear();
    frame.reserve(13 + size);
    frame.push_back('\x01');
    put_u32(frame, sub);
    put_u64(frame, log_time_ns);
    frame.append(data, size);
  }
  void send_message(Client& c, std::uint32_t sub, std::uint64_t log_time_ns, const char* data,
                    std::size_t size, std::string& frame) {
    message_frame(frame, sub, log_time_ns, data, size);
    if (send(c, frame, websocketpp::frame::opcode::binary))
      ++counts.sent;
    else
      ++counts.dropped;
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
    nlohmann::json ad = {{"op", "advertise"}, {"channels", nlohmann::json::array()}};
    for (const auto& [id, ch] : channels) ad["channels"].push_back(channel_json(id, ch));
    send_text(c, ad);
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
          if (!channels.count(ch)) {
            error(c, "subscribe: no channel " + std::to_string(ch));
          } else if (c.by_subscription.count(sub)) {
            error(c, "subscribe: subscription id " + std::to_string(sub) + " in use");
          } else if (c.by_channel.count(ch)) {
            error(c, "subscribe: channel " + std::to_string(ch) + " subscribed already");
          } else {
            c.by_subscription[sub] = ch;
            c.by_channel[ch] = sub;
            ++subscribers[ch];
            std::string frame;
            for (const auto& [key, m] : standing[ch])
              send_message(c, sub, m.first, m.second.data(), m.second.size(), frame);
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
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->channels[id] = c;
  const nlohmann::json ad = {{"op", "advertise"}, {"channels", {channel_json(id, c)}}};
  for (auto& [h, client] : impl_->clients) impl_->send_text(client, ad);
}

bool FoxgloveServer::wanted(std::uint32_t id) const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const auto it = impl_->subscribers.find(id);
  return it != impl_->subscribers.end() && it->second > 0;
}

void FoxgloveServer::publish(std::uint32_t id, std::uint64_t log_time_ns, const std::uint8_t* data,
                             std::size_t size, const std::string& standing) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const char* bytes = reinterpret_cast<const char*>(data);
  if (!standing.empty()) impl_->standing[id][standing] = {log_time_ns, std::string(bytes, size)};
  std::string frame;
  for (auto& [h, c] : impl_->clients) {
    const auto sub = c.by_channel.find(id);
    if (sub != c.by_channel.end())
      impl_->send_message(c, sub->second, log_time_ns, bytes, size, frame);
  }
}

void FoxgloveServer::time(std::uint64_t ns) {
  if (!impl_->options.simulated_time) return;
  std::string frame(1, '\x02');
  put_u64(frame, ns);
  std::lock_guard<std::mutex> lock(impl_->mutex);
  for (auto& [h, c] : impl_->clients) impl_->send(c, frame, websocketpp::frame::opcode::binary);
}

void FoxgloveServer::status(int level, const std::string& message) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  const nlohmann::json j = {{"op", "status"}, {"level", level}, {"message", message}};
  for (auto& [h, c] : impl_->clients) impl_->send_text(c, j);
}

FoxgloveServer::Counts FoxgloveServer::counts() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  Counts c = impl_->counts;
  c.clients = static_cast<long>(impl_->clients.size());
  return c;
}

}  // namespace quad::monitor
