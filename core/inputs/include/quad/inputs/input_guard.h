// Which loop samples a reader refuses before its service sees them: a sample with a bad
// number (NaN, infinite, or beyond +-1e6: no quantity of a flight in SI units comes near, and
// larger ones overflow the controllers), a quaternion far from unit norm, a step far from the ones
// its vehicle has been at, or a vehicle the scenario does not have. A refused sample is counted by
// kind; the service keeps the last good value it had (it never hears of the sample).
//
// Steps: per vehicle, the newest step taken so far is the anchor; a step more than
// max_lag_steps older (a replay) or max_lead_steps newer (a corrupt or forged step) is
// refused. A writer that was frozen, or a link that was down, comes back far ahead of the
// anchor: once resync_after refused steps in a row agree with one another (each within
// max_lead_steps after the one before), the next one that agrees is taken and becomes the
// anchor.
// resync_after 0 never moves it (lock-step, where a step jump is always an error). The
// first sample of a vehicle sets the anchor (a reader that joined late).
//
// Pure: std only. Not thread-safe (its reader's meter lock guards it). Per-vehicle state in
// VehicleSlots (a sample set's vehicles come in id order: no tree walk per sample).
#pragma once

#include <array>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "quad/common/vehicle_slots.h"

namespace quad {

// The largest magnitude a number of a loop sample may have (SI units).
constexpr double kMaxMagnitude = 1e6;

enum class Rejection { BadNumber, QuaternionNorm, PastStep, FutureStep, UnknownVehicle };
constexpr int kRejectionKinds = 5;
// "bad number", "quaternion norm", "past step", "future step", "unknown vehicle"
const char* to_string(Rejection r);

// Refused samples by kind (indexed by Rejection).
struct RejectCounts {
  std::array<long, kRejectionKinds> by_kind{};
  long& operator[](Rejection r) { return by_kind[static_cast<int>(r)]; }
  long operator[](Rejection r) const { return by_kind[static_cast<int>(r)]; }
  long total() const;
  // "bad number 2, future step 1" ("none" when nothing was refused).
  std::string describe() const;
};

struct InputGuardParams {
  long max_lag_steps = 500;            // older than the anchor by more: refused (past)
  long max_lead_steps = 500;           // newer by more: refused (future) ...
  int resync_after = 3;                // ... unless this many in a row agree; 0: never
  double quaternion_tolerance = 1e-3;  // | |q| - 1 | beyond this: refused
  // Errors: empty when valid ("max_lag_steps must be >= 0", ...).
  std::string check() const;
};

// What a reader found in one sample's numbers (filled by the DDS layer for each type).
struct SampleContent {
  bool finite = true;  // every floating-point field is finite
  bool has_quaternion = false;
  double quaternion_norm = 1.0;
};

class InputGuard {
 public:
  // `known`: the scenario's vehicles; empty: any id is known.
  explicit InputGuard(InputGuardParams params = {}, std::set<unsigned> known = {});

  // The kind of refusal, or nothing when the sample may be used (the anchor then moves).
  // Content is checked first, then the vehicle, then the step.
  bool accept(unsigned vehicle, unsigned long long step, const SampleContent& content,
              Rejection* why = nullptr);

  const RejectCounts& rejected(unsigned vehicle) const;  // zeros for a vehicle never refused
  const std::map<unsigned, RejectCounts>& rejected() const { return rejected_; }
  long resyncs() const { return resyncs_; }  // anchors moved by agreeing refused steps
  long long anchor(unsigned vehicle) const;  // -1: no step taken yet

 private:
  struct Track {
    long long anchor = -1;
    long long candidate = -1;  // the last refused step, while they agree
    int agreeing = 0;
  };
  bool refuse(unsigned vehicle, Rejection r, Rejection* why);
  InputGuardParams params_;
  std::vector<unsigned> known_;  // sorted
  VehicleSlots<Track> tracks_;
  std::map<unsigned, RejectCounts> rejected_;
  long resyncs_ = 0;
};

}  // namespace quad
