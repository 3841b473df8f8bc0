// dds_pingpong: the hop-latency floor between two processes on this machine, through the same
// participant, QoS profiles, transports and handler model as the services (quad::dds::Node).
// `pong` echoes every sample of topic bench_ping on bench_pong; `ping` sends one, and on each
// echo the next, N times, and prints round-trip p50/p99/mean. One lock-step step needs four
// sequential hops (two round trips), so 1 / (2 RTT) is the floor of lock-step steps per second.
#include <algorithm>
#include <atomic>
#include <cstdio>
#include <vector>

#include "QuadPubSubTypes.h"
#include "quad/dds/main_loop.h"

using namespace quad::dds;

int main(int argc, char** argv) {
  CLI::App app{"dds_pingpong: round-trip latency between two processes (Fast DDS floor)."};
  std::string role;
  int domain = 0;
  long n = 20000;
  std::string qos_profile = "lockstep_loop";
  app.add_option("role", role, "ping or pong")->required()->check(CLI::IsMember({"ping", "pong"}));
  app.add_option("-D,--domain", domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("-n,--round-trips", n, "round trips to time (ping)")->check(CLI::PositiveNumber);
  app.add_option("--profile", qos_profile, "QoS profile class: lockstep_loop or realtime_loop");
  CLI11_PARSE(app, argc, argv);
  return run_process(role.c_str(), [&] {
    NodeOptions no;
    no.participant.domain = domain;
    no.participant.qos_file = default_qos_file();
    no.participant.name = "bench-" + role;
    Node node(no);
    const bool ping = role == "ping";
    auto out = node.writer<quad_msgs::Measurement, quad_msgs::MeasurementPubSubType>(
        ping ? "bench_ping" : "bench_pong", qos_profile + "_writer");
    auto in = node.reader<quad_msgs::Measurement, quad_msgs::MeasurementPubSubType>(
        ping ? "bench_pong" : "bench_ping", qos_profile + "_reader");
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
      return static_cast<long>(rtt_us.size()) >= n;
    });
    const double total_s = 1e-9 * static_cast<double>(node.clock().now_ns() - t_start);
    std::sort(rtt_us.begin(), rtt_us.end());
    const auto q = [&](double f) {
      return rtt_us[static_cast<std::size_t>(f * (rtt_us.size() - 1))];
    };
    std::printf("round_trips=%zu p50_us=%.1f p99_us=%.1f mean_us=%.1f\n", rtt_us.size(), q(0.5),
                q(0.99), 1e6 * total_s / static_cast<double>(rtt_us.size()));
    return 0;
  });
}
