#include "quad/inputs/input_guard.h"

#include <algorithm>
#include <cmath>

namespace quad {

const char* to_string(Rejection r) {
  switch (r) {
    case Rejection::BadNumber:
      return "bad number";
    case Rejection::QuaternionNorm:
      return "quaternion norm";
    case Rejection::PastStep:
      return "past step";
    case Rejection::FutureStep:
      return "future step";
    case Rejection::UnknownVehicle:
      return "unknown vehicle";
  }
  return "?";
}

long RejectCounts::total() const {
  long n = 0;
  for (long c : by_kind) n += c;
  return n;
}

std::string RejectCounts::describe() const {
  std::string s;
  for (int i = 0; i < kRejectionKinds; ++i)
    if (by_kind[i] > 0)
      s += (s.empty() ? "" : ", ") + std::string(to_string(static_cast<Rejection>(i))) + " " +
           std::to_string(by_kind[i]);
  return s.empty() ? "none" : s;
}

std::string InputGuardParams::check() const {
  if (max_lag_steps < 0) return "max_lag_steps must be >= 0";
  if (max_lead_steps < 1) return "max_lead_steps must be >= 1";
  if (resync_after < 0) return "resync_after must be >= 0";
  if (!(quaternion_tolerance > 0.0 && quaternion_tolerance < 1.0))
    return "quaternion_tolerance must be in (0, 1)";
  return "";
}

InputGuard::InputGuard(InputGuardParams params, std::set<unsigned> known)
    : params_(params), known_(known.begin(), known.end()) {}

bool InputGuard::refuse(unsigned vehicle, Rejection r, Rejection* why) {
  ++rejected_[vehicle][r];
  if (why) *why = r;
  return false;
}

bool InputGuard::accept(unsigned vehicle, unsigned long long step, const SampleContent& content,
                        Rejection* why) {
  if (!content.finite) return refuse(vehicle, Rejection::BadNumber, why);
  if (content.has_quaternion &&
      !(std::abs(content.quaternion_norm - 1.0) <= params_.quaternion_tolerance))
    return refuse(vehicle, Rejection::QuaternionNorm, why);
  if (!known_.empty() && !std::binary_search(known_.begin(), known_.end(), vehicle))
    return refuse(vehicle, Rejection::UnknownVehicle, why);
  // Beyond any real flight (2^62 steps): a future step, without overflow in what follows.
  constexpr unsigned long long kMaxStep = 1ull << 62;
  Track& t = tracks_[vehicle];
  if (step > kMaxStep) {
    t.agreeing = 0;
    return refuse(vehicle, Rejection::FutureStep, why);
  }
  const long long k = static_cast<long long>(step);
  if (t.anchor < 0) {
    t.anchor = k;
    return true;
  }
  const long long ahead = k - t.anchor;
  if (ahead >= -params_.max_lag_steps && ahead <= params_.max_lead_steps) {
    if (k > t.anchor) t.anchor = k;
    t.agreeing = 0;
    return true;
  }
  const Rejection r = ahead < 0 ? Rejection::PastStep : Rejection::FutureStep;
  if (params_.resync_after > 0) {
    const bool agrees =
        t.agreeing > 0 && k >= t.candidate && k - t.candidate <= params_.max_lead_steps;
    t.agreeing = agrees ? t.agreeing + 1 : 1;
    t.candidate = k;
    if (t.agreeing > params_.resync_after) {
      // The refused ones before it were counted; this one is taken and moves the anchor.
      t.anchor = k;
      t.agreeing = 0;
      ++resyncs_;
      return true;
    }
  }
  return refuse(vehicle, r, why);
}

const RejectCounts& InputGuard::rejected(unsigned vehicle) const {
  static const RejectCounts none{};
  auto it = rejected_.find(vehicle);
  return it == rejected_.end() ? none : it->second;
}

long long InputGuard::anchor(unsigned vehicle) const {
  const Track* t = tracks_.find(vehicle);
  return t ? t->anchor : -1;
}

}  // namespace quad
