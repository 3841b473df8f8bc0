// Message latency between hosts, from the loop's link reports, and whether the hosts' clocks
// make those figures meaningless.
//
// A link's latency is the reader's receive time minus the writer's send stamp, each on its
// own host's wall clock, so across hosts it is the true latency plus the clock offset
// (reader's clock minus writer's). Per ordered pair of hosts (writer's, reader's) the latency
// is the median of its links' p50s. For a pair with traffic both ways, as in the loop (plant
// to controllers and back), the NTP estimate applies: with L_ab = d_ab + (c_b - c_a) and
// L_ba = d_ba - (c_b - c_a) and d_ab ~ d_ba,
//   offset c_b - c_a ~ (L_ab - L_ba) / 2,   round trip L_ab + L_ba (free of the offset).
// The pair is flagged when a one-way figure is negative or the offset is more than a third
// of the round trip (one direction then reads over 5 times the other: the figures mostly
// measure the clocks; processing alone made it 2.2 times on one machine, namespace test).
// One-way only: flagged when negative.
//
// Pure: std only.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

namespace quad {

struct HostLatency {
  std::string from, to;       // writer's host, reader's host
  int links = 0;              // (topic, reader, vehicle) links measured
  double latency_p50_us = 0;  // median of their p50s [us]
};

struct HostPair {
  std::string a, b;  // a < b
  double a_to_b_us = 0, b_to_a_us = 0;
  bool both_ways = false;
  double round_trip_us = 0;  // both ways only
  double offset_us = 0;      // clock of b minus clock of a, estimated; both ways only
  bool clock_suspect = false;
};

struct HostLinks {
  std::vector<HostLatency> latencies;  // by (from, to); same-host ones too
  std::vector<HostPair> pairs;         // different hosts only
};

// The writing role of a loop topic ("" for another topic).
std::string writer_role(const std::string& topic);

struct LinkSample {
  std::string topic;
  std::string reader;  // process name: role, or role-suffix
  int vehicle = 0;
  double latency_p50_us = 0;
  long samples = 0;
};

// host_of: (role, vehicle) -> host; links of an unknown host are left out.
HostLinks host_links(const std::vector<LinkSample>& links,
                     const std::map<std::pair<std::string, int>, std::string>& host_of);

}  // namespace quad
