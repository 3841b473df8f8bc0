#include "quad/observer/velocity_estimator.h"

#include <cmath>

namespace quad {
namespace {
constexpr double kTwoPi = 6.28318530717958647692;
}  // namespace

const char* to_string(VelocitySource s) {
  switch (s) {
    case VelocitySource::Observer:
      return "observer";
    case VelocitySource::FiniteDifference:
      return "finite_difference";
    case VelocitySource::Measured:
      return "measured";
  }
  return "?";
}

std::optional<VelocitySource> velocity_source_named(const std::string& name) {
  for (VelocitySource s :
       {VelocitySource::Observer, VelocitySource::FiniteDifference, VelocitySource::Measured})
    if (name == to_string(s)) return s;
  return std::nullopt;
}

VelocityEstimator::VelocityEstimator(const VelocitySourceChoice& choice,
                                     const ObserverParams& params, const ObserverState& initial,
                                     long position_period)
    : choice_(choice), observer_(params, initial), position_period_(position_period) {
  reset(initial);
}

void VelocityEstimator::reset(const ObserverState& s) {
  observer_ = Observer(observer_.params(), s);
  p_hat_ = s.p_hat_W;
  v_hat_ = s.v_hat_W;
  p_last_ = s.p_hat_W;
  elapsed_ = 0.0;
  have_last_ = false;
  v_fd_ = s.v_hat_W;
}

Vec3 VelocityEstimator::difference(const EstimatorInput& in) const {
  if (in.position_fresh && have_last_ && elapsed_ > 0.0) return (in.p_W - p_last_) / elapsed_;
  return v_fd_;
}

ObserverOutput VelocityEstimator::output(const EstimatorInput& in) const {
  ObserverOutput o;
  switch (choice_.source) {
    case VelocitySource::Observer:
      if (!in.position_fresh) return observer_.predicted_output(in.R_WB);
      return position_period_ == 1 ? observer_.output(in.p_W, in.R_WB)
                                   : observer_.sampled_output(in.p_W, in.R_WB);
    case VelocitySource::FiniteDifference:
      o.p_hat_W = in.p_W;
      o.v_hat_W = v_hat_;
      o.p_hat_dot_W = v_hat_;
      o.v_hat_dot_free_W = -observer_.params().gravity * z0();
      o.b3_W = in.R_WB * z0();
      o.p_tilde_W = Vec3::Zero();
      return o;
    case VelocitySource::Measured:
      o.p_hat_W = in.p_W;
      o.v_hat_W = in.v_W;
      o.p_hat_dot_W = in.v_W;
      o.v_hat_dot_free_W = -observer_.params().gravity * z0();
      o.b3_W = in.R_WB * z0();
      o.p_tilde_W = Vec3::Zero();
      return o;
  }
  return o;
}

void VelocityEstimator::update(const EstimatorInput& in, double thrust, double dt) {
  switch (choice_.source) {
    case VelocitySource::Observer:
      if (!in.position_fresh)
        observer_.predict(in.R_WB, thrust, dt);
      else if (position_period_ == 1)
        observer_.update(in.p_W, in.R_WB, thrust, dt);
      else
        observer_.correct_sampled(in.p_W, in.R_WB, thrust, dt, position_period_);
      return;
    case VelocitySource::FiniteDifference: {
      const Vec3 v = difference(in);
      if (in.position_fresh) {
        v_fd_ = v;
        p_last_ = in.p_W;
        have_last_ = true;
        elapsed_ = 0.0;
      }
      elapsed_ += dt;
      p_hat_ = in.p_W;
      v_hat_ += (1.0 - std::exp(-kTwoPi * choice_.cutoff_hz * dt)) * (v - v_hat_);
      return;
    }
    case VelocitySource::Measured:
      p_hat_ = in.p_W;
      v_hat_ = in.v_W;
      return;
  }
}

ObserverState VelocityEstimator::state() const {
  if (choice_.source == VelocitySource::Observer) return observer_.state();
  return {p_hat_, v_hat_};
}

}  // namespace quad
