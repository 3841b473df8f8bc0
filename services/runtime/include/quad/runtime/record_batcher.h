// Which samples of a recording feed travel together (record_feed.h sends them): a writer's
// vehicles in groups of kRecordGroup, in the order it first meets them, and a group's samples
// of kRecordBatch consecutive steps in one batch.
//
// Why groups: a batch costs its writer and the recorder a delivery (a shared-memory push, a
// wake-up of the recorder's receive thread, Fast DDS's per-sample bookkeeping), whatever its
// size. One batch per vehicle made 20 000 deliveries a second to the recorder at 512 vehicles
// and 250 Hz (5 feeds), four times the loop's own; a group of 8 makes an eighth of that, and
// a batch of 8 x 32 Truth samples (57 KiB) still fits one shared-memory or UDP message.
//
// A group's batch goes out once it holds each member's sample of its kRecordBatch steps; when
// a sample comes for a step kRecordBatch or more after the batch's first (a member that gave
// no sample for a step holds nothing up); once every member still flying gave its sample of
// the last step (a member that crashed or stopped never gives its own: it is not waited
// for); and at flush_all(). So it never holds more than
// capacity(). Groups' first batches are shorter by 0, 1, ..., kRecordBatch - 1 steps in the order
// the groups are formed, so that a step sends the batches of 1/kRecordBatch of the groups, not all
// of them every kRecordBatch steps. Pure: std only (Msg: a generated loop type, with vehicle_id()
// and header().step()).
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <vector>

#include "quad/common/vehicle_slots.h"

namespace quad::dds {

inline constexpr unsigned kRecordBatch = 32;  // steps per batch
inline constexpr unsigned kRecordGroup = 8;   // vehicles per batch

template <typename Msg>
class RecordBatcher {
 public:
  // `send(group, samples)`: a batch out; it may swap `samples` with an empty vector.
  using Send = std::function<void(unsigned group, std::vector<Msg>& samples)>;
  RecordBatcher(long last_step, Send send, unsigned group_vehicles = kRecordGroup,
                unsigned steps = kRecordBatch)
      : last_(last_step), send_(std::move(send)), group_vehicles_(group_vehicles), steps_(steps) {}

  // Call with every sample written on the loop topic, once per vehicle and step.
  void add(const Msg& m) {
    const long k = static_cast<long>(m.header().step());
    const Place at = place_of(m.vehicle_id());
    Group& g = groups_[at.group];
    g.latest[at.slot] = k;
    if (!g.samples.empty() && k >= g.first + g.span) flush(g);
    if (g.samples.empty()) g.first = k;
    g.samples.push_back(m);
    const bool whole = g.samples.size() >= g.latest.size() * static_cast<std::size_t>(g.span);
    if (whole || (k >= last_ && last_given(g))) flush(g);
  }
  // Sends every batch begun (the run's end, or a run stopped early).
  void flush_all() {
    for (Group& g : groups_)
      if (!g.samples.empty()) flush(g);
  }
  std::size_t groups() const { return groups_.size(); }
  // The most samples a batch holds.
  std::size_t capacity() const { return std::size_t{group_vehicles_} * steps_; }

 private:
  struct Group {
    unsigned index = 0;
    long first = 0;            // the step of the batch's first sample
    long span = 0;             // steps the batch covers
    std::vector<long> latest;  // per member: the step of its latest sample
    std::vector<Msg> samples;
  };
  struct Place {
    unsigned group = 0, slot = 0;
  };
  Place place_of(unsigned vehicle) {
    if (const Place* p = place_.find(vehicle)) return *p;
    const Place p{static_cast<unsigned>(placed_ / group_vehicles_),
                  static_cast<unsigned>(placed_ % group_vehicles_)};
    ++placed_;
    if (p.group == groups_.size()) {
      Group fresh;
      fresh.index = p.group;
      fresh.span = static_cast<long>(steps_ - p.group % steps_);  // the stagger (header)
      fresh.samples.reserve(capacity());
      groups_.push_back(std::move(fresh));
    }
    groups_[p.group].latest.push_back(-1);
    place_.emplace(vehicle, Place{p});
    return p;
  }
  // Every member still flying gave its last step: one that gave neither it nor the step
  // before stopped (crashed, done), and is not waited for.
  bool last_given(const Group& g) const {
    return std::all_of(g.latest.begin(), g.latest.end(),
                       [&](long k) { return k >= last_ || k < last_ - 1; });
  }
  void flush(Group& g) {
    send_(g.index, g.samples);
    g.samples.clear();
    g.span = steps_;
  }

  long last_;
  Send send_;
  unsigned group_vehicles_, steps_;
  VehicleSlots<Place> place_;  // by vehicle
  std::vector<Group> groups_;
  std::size_t placed_ = 0;
};

}  // namespace quad::dds
