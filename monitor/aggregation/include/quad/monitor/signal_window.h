// One error signal as the live monitor shows it: the current value, the RMS over a sliding
// window of simulation time, and the maximum over the run. Pure: std only.
#pragma once

#include <deque>
#include <utility>

namespace quad {

class SignalWindow {
 public:
  // `window_s` > 0: the RMS covers samples with t > t_latest - window_s [s].
  explicit SignalWindow(double window_s = 1.0) : window_(window_s) {}

  // Adds the value at time t (t not decreasing). A non-finite value is not added: it is
  // counted (non_finite()) and leaves the statistics as they were.
  void add(double t, double value);

  bool empty() const { return samples_.empty(); }
  double current() const { return samples_.empty() ? 0.0 : samples_.back().second; }
  double rms() const;                  // over the window; 0 when empty
  double max() const { return max_; }  // over the run
  double window_max() const;           // over the window
  long non_finite() const { return non_finite_; }

 private:
  double window_;
  std::deque<std::pair<double, double>> samples_;  // (t, value) within the window
  double max_ = 0.0;
  long non_finite_ = 0;
};

}  // namespace quad
