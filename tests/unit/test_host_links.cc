// Latency between hosts and the clock check (quad/monitor/host_links.h), against hand arithmetic.
#include <gtest/gtest.h>

#include "quad/monitor/host_links.h"

using quad::host_links;
using quad::LinkSample;

namespace {
// Vehicle 0: plant on host "p", the three controllers on "c", the recorder elsewhere.
const std::map<std::pair<std::string, int>, std::string> kHostOf = {
    {{"plant", 0}, "p"}, {{"observer", 0}, "c"}, {{"position", 0}, "c"}, {{"attitude", 0}, "c"}};
}  // namespace

TEST(HostLinks, MediansPerDirectionAndTheNtpEstimate) {
  // True one-way latency 100 us both ways; c's clock 2000 us ahead of p's:
  // p -> c reads 100 + 2000 = 2100 us, c -> p reads 100 - 2000 = -1900 us.
  const std::vector<LinkSample> links = {
      {"measurement", "observer-c", 0, 2100, 10}, {"measurement", "attitude-c", 0, 2080, 10},
      {"measurement", "attitude-c", 0, 2140, 10},  // p -> c: median of 2080, 2100, 2140 = 2100
      {"actuator", "plant-p", 0, -1900, 10},       // c -> p
      {"estimate", "position-c", 0, 40, 10},       // c -> c: same host
  };
  const auto h = host_links(links, kHostOf);
  ASSERT_EQ(h.latencies.size(), 3u);
  EXPECT_EQ(h.latencies[0].from, "c");
  EXPECT_EQ(h.latencies[0].to, "c");
  EXPECT_DOUBLE_EQ(h.latencies[2].latency_p50_us, 2100.0);
  EXPECT_EQ(h.latencies[2].links, 3);
  ASSERT_EQ(h.pairs.size(), 1u);
  const auto& p = h.pairs[0];
  EXPECT_EQ(p.a, "c");
  EXPECT_EQ(p.b, "p");
  EXPECT_TRUE(p.both_ways);
  EXPECT_DOUBLE_EQ(p.round_trip_us, 200.0);  // -1900 + 2100: the offset cancels
  EXPECT_DOUBLE_EQ(p.offset_us, -2000.0);    // clock of p minus clock of c: (-1900 - 2100) / 2
  EXPECT_TRUE(p.clock_suspect);
}

TEST(HostLinks, SynchronisedClocksAreNotFlagged) {
  // 120 us one way, 90 us back: offset 15 us, a third of the 210 us round trip is 70 us.
  const auto h = host_links(
      {{"measurement", "observer-c", 0, 120, 5}, {"actuator", "plant-p", 0, 90, 5}}, kHostOf);
  ASSERT_EQ(h.pairs.size(), 1u);
  EXPECT_DOUBLE_EQ(h.pairs[0].offset_us, (90.0 - 120.0) / 2);  // clock of p minus c's
  EXPECT_FALSE(h.pairs[0].clock_suspect);
  // 300 us one way, 50 us back: offset 125 us > 350 / 3: flagged.
  EXPECT_TRUE(
      host_links({{"measurement", "observer-c", 0, 300, 5}, {"actuator", "plant-p", 0, 50, 5}},
                 kHostOf)
          .pairs[0]
          .clock_suspect);
}

TEST(HostLinks, OneWayOnlyIsFlaggedWhenNegativeAndUnknownHostsAreLeftOut) {
  auto h = host_links(
      {{"measurement", "observer-c", 0, -5, 5}, {"measurement", "observer-x", 7, 50, 5}}, kHostOf);
  ASSERT_EQ(h.pairs.size(), 1u);
  EXPECT_FALSE(h.pairs[0].both_ways);
  EXPECT_DOUBLE_EQ(h.pairs[0].b_to_a_us, -5.0);  // p -> c, with a = "c", b = "p"
  EXPECT_TRUE(h.pairs[0].clock_suspect);
  h = host_links({{"measurement", "observer-c", 0, 30, 0}}, kHostOf);  // no samples yet
  EXPECT_TRUE(h.latencies.empty());
}
