// What a reader sees of its input link, per vehicle (quad/inputs/link_health.h): every sample it
// takes (step gaps, send-to-take latency, rate, age) and its DDS status events, which name an
// instance or a writer and are mapped to vehicles here (a deadline miss names the instance,
// a sample set (sample_set.h), and counts on every vehicle whose latest sample came in it;
// a liveliness loss names the writer, and counts on every vehicle that writer served last).
// Fed by Reader::take_each (one Pass, one lock, per sample set; per-vehicle state in slots,
// quad/common/vehicle_slots.h) and by the reader's listener, on DDS threads; read by the
// process's link reports (Node::report_links). With a guard (quad/inputs/input_guard.h), samples
// are admitted or refused here first, and the refusals are counted per vehicle. Thread-safe.
#pragma once

#include <fastdds/rtps/common/InstanceHandle.h>

#include <algorithm>
#include <memory>
#include <mutex>
#include <set>
#include <utility>
#include <vector>

#include "quad/common/vehicle_slots.h"
#include "quad/inputs/input_guard.h"
#include "quad/inputs/link_health.h"

namespace quad::dds {

class LinkMeter {
 public:
  using Handle = eprosima::fastrtps::rtps::InstanceHandle_t;

  // Checks every sample from now on (before the first one).
  void guard(const InputGuardParams& params, std::set<unsigned> known) {
    std::lock_guard<std::mutex> lock(mutex_);
    guard_ = std::make_unique<InputGuard>(params, std::move(known));
  }

  // A reader's pass over the samples of one sample set (or one lone sample): the meter's lock
  // is taken once for all of them, not per sample.
  class Pass {
   public:
    explicit Pass(LinkMeter& meter) : m_(meter), lock_(meter.mutex_) {}
    // Whether the service may have this sample (always, without a guard); a refusal is
    // counted and its kind given in `why`; `first` tells whether it is the vehicle's first of
    // that kind.
    bool admit(unsigned vehicle, unsigned long long step, const SampleContent& content,
               Rejection* why, bool* first) {
      if (!m_.guard_ || m_.guard_->accept(vehicle, step, content, why)) return true;
      *first = m_.guard_->rejected(vehicle)[*why] == 1;
      return false;
    }
    // A sample the service gets: `instance` is the DDS instance it came in (its set's),
    // `writer` the DDS writer that sent it.
    void on_sample(unsigned vehicle, long step, long long send_ns, long long recv_ns,
                   const Handle& instance, const Handle& writer) {
      Link& l = m_.links_[vehicle];
      l.health.on_sample(step, send_ns, recv_ns);
      l.instance = instance;
      if (!l.has_writer) {
        l.writer = writer;
        l.has_writer = true;
      } else if (!(l.writer == writer)) {
        l.writer = writer;
        l.health.on_writer_change();
      }
    }

   private:
    LinkMeter& m_;
    std::lock_guard<std::mutex> lock_;
  };

  // A deadline miss names an instance: it counts on every vehicle whose latest sample came in it.
  void on_deadline_missed(const Handle& instance, long count) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& s : links_)
      if (s.value.instance == instance) s.value.health.on_deadline_missed(count);
  }
  // A liveliness loss names a writer: it counts on every vehicle it served last.
  void on_liveliness_lost(const Handle& writer, long count) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& s : links_)
      if (s.value.has_writer && s.value.writer == writer) s.value.health.on_liveliness_lost(count);
  }
  // Every vehicle's link so far, by vehicle id (in increasing order). The lock is taken for
  // one link at a time, and the latency percentiles are selected without it: a report never
  // holds up the reader's samples for more than one link's copy.
  std::vector<std::pair<unsigned, LinkStats>> stats(long long now_ns) const {
    std::vector<std::pair<unsigned, LinkStats>> out;
    std::vector<double> latencies;
    // A walk by vehicle id, one lock per link: a vehicle added meanwhile is met in its place.
    bool any = false;
    unsigned last = 0;
    while (true) {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        const auto it = any ? links_.after(last) : links_.begin();
        if (it == links_.end()) break;
        any = true;
        last = it->vehicle;
        out.emplace_back(it->vehicle, it->value.health.counts(now_ns));
        if (guard_) out.back().second.rejected = guard_->rejected(it->vehicle);
        latencies.assign(it->value.health.latencies_us().begin(),
                         it->value.health.latencies_us().end());
      }
      set_latency_percentiles(out.back().second, latencies);
    }
    // Vehicles whose every sample was refused (an unknown id, say) have no link otherwise.
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (guard_)
        for (const auto& [vehicle, counts] : guard_->rejected())
          if (!links_.find(vehicle)) {
            LinkStats st;
            st.rejected = counts;
            out.emplace_back(vehicle, st);
          }
    }
    std::sort(out.begin(), out.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    return out;
  }

 private:
  struct Link {
    LinkHealth health;
    Handle instance;  // of the vehicle's latest sample
    Handle writer;    // of the vehicle's latest sample
    bool has_writer = false;
  };
  mutable std::mutex mutex_;
  VehicleSlots<Link> links_;  // by vehicle id
  std::unique_ptr<InputGuard> guard_;
};

}  // namespace quad::dds
