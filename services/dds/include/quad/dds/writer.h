// Typed writers (Node::writer): the sample sets of the loop topics (sample_set.h), and their
// latest sample per vehicle for late readers. A loop sample written without a send time
// (0) gets the node's wall clock's (clock.h) when its set goes out (one reading per set).
#pragma once

#include <algorithm>
#include <chrono>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "quad/common/vehicle_slots.h"
#include "quad/dds/clock.h"
#include "quad/dds/endpoint.h"
#include "quad/dds/sample_traits.h"

namespace quad::dds {

// On a topic of sample sets (sample_set.h), a writer remembers its latest sample per vehicle,
// so that it can send it again to a reader that matches late (in lock-step the loop waits for
// that reader; receivers drop a sample of a step they already have); other topics keep nothing
// (a record feed's late reader gets the writer's history instead). It gathers
// the samples written until flush() (Node::flush_sets) and sends them as sets; a second
// sample of a vehicle already gathered sends the gathered ones first (a set holds one sample
// per vehicle, in the order written). Each vehicle has a fixed part: the first `part_vehicles`
// vehicles written (at most kSampleSetMax; set_part_vehicles) go in part 0, the next in part 1,
// and so on, whichever of them a flush has; a part whose vehicles are all gathered goes out
// then, without waiting for flush() (with what else was gathered).
template <typename Msg>
class Writer {
 public:
  // Sends gathered samples as one set: `n` of them from `first` (the whole of `gathered`, or a
  // part of it when it holds more than a set takes); it may borrow `gathered` meanwhile.
  using SetSender = std::function<bool(std::vector<Msg>& gathered, std::size_t first, std::size_t n,
                                       unsigned part)>;
  Writer() = default;
  // `retire_sets`: disposes and unregisters every set instance written (retire()).
  Writer(fdds::DataWriter* w, std::shared_ptr<EndpointListener> l, const WallClock* clock,
         SetSender send_set = nullptr, std::function<void()> retire_sets = nullptr,
         std::size_t part_vehicles = kSampleSetMax)
      : w_(w), l_(std::move(l)), clock_(clock), gather_(std::make_shared<Gather>()) {
    gather_->send = std::move(send_set);
    gather_->retire = std::move(retire_sets);
    gather_->part_vehicles = std::clamp<std::size_t>(part_vehicles, 1, kSampleSetMax);
  }
  // Throws DdsError when the sample cannot be written (e.g. a reliable reader stopped
  // acknowledging for longer than the profile's max_blocking_time): never a silent loss.
  void write(const Msg& m) {
    if constexpr (has_set<Msg>::value) {
      // No reader has matched yet (the truth topic, in a run without a monitor of it): the
      // sample is only remembered, not serialized into a history nobody reads; a reader that
      // matches later gets each vehicle's latest (resend_to_new_readers), as one that matches
      // after the writes would. Once a set went out, every write does (the instances keep their
      // deadline).
      if (!sent_any() && l_->status.matched.load() == 0) {
        remember(latest_[m.vehicle_id()], m);
        return;
      }
      Gather& g = *gather_;
      Place& place = g.place[m.vehicle_id()];
      if (!place.placed) {  // a vehicle keeps the part it is first given
        place.part = static_cast<unsigned>(g.placed++ / g.part_vehicles);
        place.placed = true;
      }
      if (place.round == g.round) flush();  // the vehicle is in the set gathered already
      place.round = g.round;
      g.pending.push_back(m);
      remember(latest_[m.vehicle_id()], m);
      if (g.filling.size() <= place.part) g.filling.resize(place.part + 1, 0);
      if (++g.filling[place.part] == g.part_vehicles) flush();  // a whole part: out now
      return;
    }
    if (!w_->write(const_cast<Msg*>(&m))) fail();
  }
  // Sends what was gathered (sample sets; nothing otherwise).
  void flush() {
    if constexpr (has_set<Msg>::value) {
      auto& p = gather_->pending;
      ++gather_->round;
      std::fill(gather_->filling.begin(), gather_->filling.end(), 0);
      if (p.empty()) return;
      // One send time for the set (a sample written without one): when it goes out.
      if constexpr (is_stamped<Msg>::value)
        if (clock_) {
          const long long now = clock_->now_ns();
          for (Msg& m : p)
            if (m.header().send_time_ns() == 0) m.header().send_time_ns(now);
        }
      // One set per part, in the order gathered (a run of samples of one part; a part holds at
      // most part_vehicles).
      const auto part_of = [this](const Msg& m) { return gather_->place[m.vehicle_id()].part; };
      for (std::size_t first = 0; first < p.size();) {
        const unsigned part = part_of(p[first]);
        std::size_t end = first + 1;
        while (end < p.size() && end - first < gather_->part_vehicles && part_of(p[end]) == part)
          ++end;
        if (!gather_->send(p, first, end - first, part)) fail();
        gather_->sent = true;
        first = end;
      }
      p.clear();
    }
  }
  // Leaves as a well-behaved writer does: what was gathered goes out, then every instance
  // this writer wrote is disposed and unregistered (its readers stop expecting it by their
  // deadline). For sample sets only (a per-vehicle instance may be another writer's too).
  void retire() {
    if constexpr (has_set<Msg>::value) {
      flush();
      gather_->retire();
    }
  }
  // Sends every vehicle's latest sample again if readers matched since the last call (loop
  // topics: only their writers keep the latest; a record feed's late reader gets its history).
  void resend_to_new_readers() {
    static_assert(has_set<Msg>::value, "only a writer of sample sets keeps each vehicle's latest");
    const int matched = l_->status.matched;
    if (matched > matched_seen_ && !latest_.empty()) {
      flush();
      for (const auto& s : latest_) gather_->pending.push_back(s.value);
      flush();
    }
    matched_seen_ = matched;
  }
  const EndpointStatus& status() const { return l_->status; }
  // Waits until every matched reliable reader acknowledged what was written.
  bool wait_for_acks(std::chrono::milliseconds timeout) {
    flush();
    return w_->wait_for_acknowledgments(
               eprosima::fastrtps::Duration_t(static_cast<double>(timeout.count()) * 1e-3)) == 0;
  }
  fdds::DataWriter* raw() const { return w_; }

 private:
  // A vehicle's part of the writer's sets, fixed at its first sample: a reader's deadline is
  // per part (a DDS instance), so a part whose vehicles moved to another would look silent
  // (with parts numbered per flush, a process that flushed a step's vehicles in two goes,
  // as they came in, left part 1 unwritten, and every reader missed its deadline on it all
  // run long). The round it was last gathered in.
  struct Place {
    unsigned part = 0;
    bool placed = false;
    unsigned long round = 0;
  };
  // What flush() needs, shared by the copies of this writer (Node::flush_sets holds one).
  struct Gather {
    std::vector<Msg> pending;
    unsigned long round = 1;    // sets gathered so far, this one included
    VehicleSlots<Place> place;  // by vehicle
    std::size_t placed = 0;     // vehicles given a part so far
    std::size_t part_vehicles = kSampleSetMax;
    std::vector<std::size_t> filling;  // by part: its vehicles gathered since the last flush
    SetSender send;
    std::function<void()> retire;
    bool sent = false;  // a set went out
  };
  bool sent_any() const { return gather_->sent; }
  // Readers matched at the first write get it: only later ones need a resend.
  void remember(Msg& latest, const Msg& m) {
    if (!seen_) {
      matched_seen_ = l_->status.matched;
      seen_ = true;
    }
    latest = m;
  }
  [[noreturn]] void fail() const {
    throw DdsError("cannot write on '" + w_->get_topic()->get_name() +
                   "' (a reliable reader stopped acknowledging?)");
  }
  fdds::DataWriter* w_ = nullptr;
  std::shared_ptr<EndpointListener> l_;
  const WallClock* clock_ = nullptr;
  std::shared_ptr<Gather> gather_;
  VehicleSlots<Msg> latest_;  // by vehicle (quad/common/vehicle_slots.h)
  bool seen_ = false;         // a sample was written
  int matched_seen_ = 0;
};

}  // namespace quad::dds
