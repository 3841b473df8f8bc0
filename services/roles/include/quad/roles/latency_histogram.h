// Latencies [us] kept as counts in 1 us bins up to 100 ms, and the largest seen: the same
// memory (400 KB) for any run length. (The plant kept every loop latency in a vector: 19 MB
// for 16 vehicles over 10 minutes at 250 Hz, growing with the run.) Quantiles to 1 us.
// Pure: std only.
#pragma once

#include <cstdint>
#include <vector>

namespace quad::roles {

class LatencyHistogram {
 public:
  static constexpr int kBins = 100'000;  // [0, 100 ms) in 1 us bins; beyond: the last

  void add(double us);
  long count() const { return count_; }
  double max() const { return max_; }
  // The sample of rank floor(q (count - 1)) in increasing order, as the centre of its 1 us
  // bin (the largest sample itself when it is the last bin's); 0 when there is none.
  double quantile(double q) const;

 private:
  std::vector<std::uint32_t> bins_ = std::vector<std::uint32_t>(kBins, 0);
  long count_ = 0;
  double max_ = 0.0;
};

}  // namespace quad::roles
