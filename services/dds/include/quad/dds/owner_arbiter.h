// Which writer of a vehicle's commands a reader follows: exclusive ownership decided by the
// reader itself, from the strength each writer stamps in its samples and the time it last
// heard each one.
//
// Why not DDS's EXCLUSIVE ownership: in Fast DDS 2.9 the instance did not always pass from
// a SIGKILLed writer to the writer that replaced it (same strength, restarted; or the
// standby's, lower): in about one run in four the plant kept waiting for the dead writer
// (for good, or for 4 s), and the failsafe flew the vehicle. The actuator topic is SHARED
// now and every reader of it arbitrates here, with the rule of DDS exclusive ownership:
// the owner is the strongest writer alive, where alive means heard within the liveliness
// lease of the reader's profile.
//
//   - A sample of the owner is taken.
//   - A stronger writer takes over at its first sample.
//   - A writer of the same or lower strength takes over only once the owner has been silent
//     for longer than the lease, or is gone (unmatched); with an infinite lease, only then.
//   - Ties keep the current owner (DDS breaks them by GUID; keeping is stabler and a tie
//     happens only with a restarted controller beside its dead self).
//
// Pure (std only), keyed by any ordered, default-constructible writer id; thread-safe (forget()
// comes from the reader's listener thread).
#pragma once

#include <mutex>

#include "quad/common/vehicle_slots.h"

namespace quad::dds {

template <typename WriterKey>
class OwnerArbiter {
 public:
  // lease_ns <= 0: infinite (a writer is alive until it is unmatched).
  explicit OwnerArbiter(long long lease_ns) : lease_ns_(lease_ns) {}

  // Whether the sample `writer` (with `strength`) sent for `vehicle`, taken at now_ns, is
  // the owner's (then it becomes the owner if it was not).
  bool accept(unsigned vehicle, const WriterKey& writer, long strength, long long now_ns) {
    return Pass(*this).accept(vehicle, writer, strength, now_ns);
  }
  // The same for the samples of one sample set, under one lock.
  class Pass {
   public:
    explicit Pass(OwnerArbiter& a) : a_(a), lock_(a.mutex_) {}
    bool accept(unsigned vehicle, const WriterKey& writer, long strength, long long now_ns) {
      Owner& o = a_.owner_[vehicle];
      if (!o.known) {
        o = Owner{writer, strength, now_ns, false, true};
        return true;
      }
      const bool same = !(o.writer < writer) && !(writer < o.writer);
      const bool owner_alive = !o.gone && (a_.lease_ns_ <= 0 || now_ns - o.last_ns <= a_.lease_ns_);
      if (same || !owner_alive || strength > o.strength) {
        if (!same) ++a_.changes_;
        o = Owner{writer, strength, now_ns, false, true};
        return true;
      }
      return false;
    }

   private:
    OwnerArbiter& a_;
    std::lock_guard<std::mutex> lock_;
  };
  // The writer is gone (unmatched): whatever it owned passes at the next sample of another.
  void forget(const WriterKey& writer) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& s : owner_)
      if (s.value.known && !(s.value.writer < writer) && !(writer < s.value.writer))
        s.value.gone = true;
  }
  // Hand-overs so far, over every vehicle (the first owner of each is not one).
  long changes() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return changes_;
  }

 private:
  struct Owner {
    WriterKey writer{};
    long strength = 0;
    long long last_ns = 0;
    bool gone = false;
    bool known = false;  // false: no sample of the vehicle yet
  };
  const long long lease_ns_;
  mutable std::mutex mutex_;
  VehicleSlots<Owner> owner_;
  long changes_ = 0;
};

}  // namespace quad::dds
