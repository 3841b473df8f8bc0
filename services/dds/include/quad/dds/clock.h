// The wall clock of a process: CLOCK_REALTIME, plus an offset for a host whose clock is off
// (--clock-offset: what the monitor's clock check does with it). Send stamps and receive times
// are on it; control runs on the steady clock (steady_ns) and is not affected. A value each
// process builds from its options and hands to what stamps: no process-wide state.
#pragma once

namespace quad::dds {

class WallClock {
 public:
  explicit WallClock(double offset_s = 0.0) : offset_ns_(static_cast<long long>(offset_s * 1e9)) {}
  long long now_ns() const;  // [ns] since the epoch
  double offset_s() const { return static_cast<double>(offset_ns_) * 1e-9; }

 private:
  long long offset_ns_;
};

}  // namespace quad::dds
