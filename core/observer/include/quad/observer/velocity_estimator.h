// Where the position loop's velocity comes from, chosen per vehicle (`velocity_source`; docs/
// math.md, "Velocity baselines"): the same ObserverOutput (observer.h) from one of
//   observer           the Luenberger observer of eq. (4) (the paper; default): with a position
//                      every step, eq. (4) as it is; with one every N > 1 steps, predicts by its
//                      model in between and jumps at each sample (observer.h, correct_sampled);
//   finite_difference  what one does without an observer: p_hat = the measured position, v_hat
//                      = the difference of the last two position samples over their interval,
//                      through a first-order low-pass of cutoff f_c,
//                        v_hat_{k+1} = v_hat_k + a (v_fd - v_hat_k),  a = 1 - exp(-2 pi f_c dt);
//                      as the observer's v_hat of step k is its state before step k's sample
//                      (the step order's output-then-update), step k's v_hat is the filter of
//                      the differences up to step k - 1: one control step later than a filter
//                      that took this step's sample first (besides the difference's own half
//                      sample period and the filter's 1 / (2 pi f_c));
//   measured           the velocity sensor (quad/plant/sensors.h), the case the paper avoids:
//                      p_hat, v_hat the measured ones held between samples.
// For both, v_hat_dot is the thrust model's (T/m) b3 - g z0 (b3 from the measured attitude):
// differentiating a differenced noisy position once more for the position loop's u_dot
// diverges with millimetre noise (docs/math.md, "Velocity baselines").
// The estimate's innovation p_tilde is 0 for the last two.
//
// Inputs:     EstimatorInput {measured p [m], R_WB, v [m/s], which are new samples}, thrust T [N].
// Outputs:    ObserverOutput.
// State:      the source's (ObserverState for the observer; see state()).
// Parameters: VelocitySourceChoice {source, f_c [Hz]}, ObserverParams.
// Pure math: Eigen and std only.
#pragma once

#include <optional>
#include <string>

#include "quad/observer/observer.h"

namespace quad {

enum class VelocitySource { Observer, FiniteDifference, Measured };

struct VelocitySourceChoice {
  VelocitySource source = VelocitySource::Observer;
  double cutoff_hz = 10.0;  // finite_difference: f_c [Hz], > 0
};

const char* to_string(VelocitySource s);
// "observer", "finite_difference", "measured"; none for another name.
std::optional<VelocitySource> velocity_source_named(const std::string& name);

// One step's measurement as an estimator sees it.
struct EstimatorInput {
  Vec3 p_W = Vec3::Zero();  // measured position (held between samples) [m]
  Mat3 R_WB = Mat3::Identity();
  Vec3 v_W = Vec3::Zero();     // measured velocity (velocity sensor only) [m/s]
  bool position_fresh = true;  // p_W is a new sample at this step
  bool velocity_fresh = false;
};

class VelocityEstimator {
 public:
  // `position_period`: the position sensor's period in control steps (N; 1: every step).
  VelocityEstimator(const VelocitySourceChoice& choice, const ObserverParams& params,
                    const ObserverState& initial = {}, long position_period = 1);

  // The estimate at step k from its measurement (state unchanged).
  ObserverOutput output(const EstimatorInput& in) const;
  // Advances from t_k to t_k + dt with the measurement of step k and the thrust T [N] applied
  // over the step.
  void update(const EstimatorInput& in, double thrust, double dt);
  // Starts again at `s` (a vehicle joining a flight under way).
  void reset(const ObserverState& s);

  // p_hat, v_hat now (the finite difference: the last position sample and the filtered
  // velocity; measured: the last samples).
  ObserverState state() const;
  const ObserverParams& params() const { return observer_.params(); }
  VelocitySource source() const { return choice_.source; }

 private:
  Vec3 difference(const EstimatorInput& in) const;  // v_fd at this step

  VelocitySourceChoice choice_;
  Observer observer_;
  long position_period_;
  // finite_difference and measured
  Vec3 p_hat_ = Vec3::Zero();   // the last measured position [m]
  Vec3 v_hat_ = Vec3::Zero();   // filtered (finite_difference) or last measured [m/s]
  Vec3 p_last_ = Vec3::Zero();  // finite_difference: the last position sample [m]
  double elapsed_ = 0.0;        // since it [s]
  bool have_last_ = false;
  Vec3 v_fd_ = Vec3::Zero();  // the last difference [m/s]
};

}  // namespace quad
