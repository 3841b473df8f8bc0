// dds_pingpong: the hop-latency floor on this machine, through the same participant, QoS
// profiles, transports and handler model as the services (quad::dds::Node), in a ring of
// processes shaped like the lock-step loop. `ping` sends one sample on bench_hop0 and, on each
// that comes back round the ring, the next, N times, and prints the loop time's p50/p99/mean;
// `relay --hop I` (I = 1 .. hops-1) echoes every sample of bench_hop<I-1> on bench_hop<I>; ping
// reads bench_hop<hops-1>. With --hops 4 (ping and three relays) a loop is what a lock-step
// step needs at least: four sequential hops between four processes (plant, observer, position
// and attitude), so 1 / loop time is the floor of lock-step steps per second. `pong` is
// `relay --hop 1` of a two-process ring (a round trip).
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <vector>

#include "QuadPubSubTypes.h"
#include "quad/cli/cli.h"
#include "quad/runtime/main_loop.h"

using namespace quad::dds;

namespace {
std::string hop_topic(int i) { return "bench_hop" + std::to_string(i); }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dds_pingpong: loop time of a ring of processes through Fast DDS (the hop floor)."};
  std::string role;
  int domain = 0;
  long n = 20000;
  int hops = 2;
  int hop = 1;
  std::string qos_profile = "lockstep_loop";
  app.add_option("role", role, "ping (sends and times), relay (echoes), pong (relay --hop 1)")
      ->required()
      ->check(CLI::IsMember({"ping", "pong", "relay"}));
  app.add_option("-D,--domain", domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("-n,--round-trips", n, "loops to time (ping)")->check(CLI::Range(1L, 100000000L));
  app.add_option("--hops", hops, "hops in the ring (ping): ping and hops-1 relays")
      ->check(CLI::Range(2, 16))
      ->capture_default_str();
  app.add_option("--hop", hop, "relay: the hop this process makes (1 .. hops-1)")
      ->check(CLI::Range(1, 15))
      ->capture_default_str();
  bool localhost_only = false;
  app.add_flag("--localhost-only", localhost_only, "discovery and UDP on loopback only");
  app.add_option("--profile", qos_profile, "QoS profile class: lockstep_loop or realtime_loop");
  quad::cli::add_version(app);
  if (const auto rc = quad::cli::parse(app, argc, argv)) return *rc;
  if (role == "pong") hop = 1;
  return run_process(role.c_str(), [&] {
    NodeOptions no;
    no.participant.domain = domain;
    no.participant.qos_file = default_qos_file();
    no.participant.localhost_only = localhost_only;
    no.participant.name = "bench-" + role + (role == "ping" ? "" : std::to_string(hop));
    Node node(no);
    const bool ping = role == "ping";
    auto out = node.writer<quad_msgs::Measurement, quad_msgs::MeasurementPubSubType>(
        hop_topic(ping ? 0 : hop), qos_profile + "_writer");
    auto in = node.reader<quad_msgs::Measurement, quad_msgs::MeasurementPubSubType>(
        hop_topic(ping ? hops - 1 : hop - 1), qos_profile + "_reader");
    if (!ping) {
      run_until_done(node, [&] {
        in.take_each([&](const quad_msgs::Measurement& m) { out.write(m); });
        return false;
      });
      return 0;
    }
    while ((out.status().matched < 1 || in.status().matched < 1) && !stop_requested())
      node.wakeup().wait_for(std::chrono::milliseconds(10));
    const long warmup = std::min(1000L, n / 10);
    std::vector<double> rtt_us;
    rtt_us.reserve(static_cast<std::size_t>(n));
    long sent = 0;
    long long t_sent = 0;
    const auto send = [&] {
      quad_msgs::Measurement m;
      m.vehicle_id(0);
      m.header().step(static_cast<unsigned long long>(sent++));
      t_sent = node.clock().now_ns();
      out.write(m);
    };
    send();
    long long t_start = 0;
    run_until_done(node, [&] {
      in.take_each([&](const quad_msgs::Measurement& m) {
        if (static_cast<long>(m.header().step()) != sent - 1) return;
        const long k = sent - 1;
        if (k == warmup) t_start = node.clock().now_ns();
        if (k >= warmup)
          rtt_us.push_back(1e-3 * static_cast<double>(node.clock().now_ns() - t_sent));
        if (k < warmup + n) send();
      });
      // Until the first timed loop, a sample sent before every relay had matched its
      // neighbours may be lost: sent again after 200 ms (a late echo is ignored).
      if (t_start == 0 && node.clock().now_ns() - t_sent > 200'000'000LL) {
        --sent;
        send();
      }
      return static_cast<long>(rtt_us.size()) >= n;
    });
    const double total_s = 1e-9 * static_cast<double>(node.clock().now_ns() - t_start);
    std::sort(rtt_us.begin(), rtt_us.end());
    const auto q = [&](double f) {
      return rtt_us[static_cast<std::size_t>(f * (rtt_us.size() - 1))];
    };
    std::printf("round_trips=%zu hops=%d p50_us=%.1f p99_us=%.1f mean_us=%.1f\n", rtt_us.size(),
                hops, q(0.5), q(0.99), 1e6 * total_s / static_cast<double>(rtt_us.size()));
    return 0;
  });
}
