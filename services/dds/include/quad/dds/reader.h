// Typed readers (Node::reader): every sample (alone, or out of a sample set) through the
// stages of its chain (node.h, ReaderChain), in this order: the process's fault injection, the
// input guard, the ownership arbitration, the link meter; then to the service.
#pragma once

#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <map>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "quad/dds/clock.h"
#include "quad/dds/endpoint.h"
#include "quad/dds/fault_gate.h"
#include "quad/dds/sample_content.h"
#include "quad/dds/sample_traits.h"

namespace quad::dds {

template <typename Msg>
class Reader {
 public:
  Reader() = default;
  // `faults`: the fault injection stage (none: nullptr). The input guard, ownership and link
  // meter stages are the listener's (set up by Node::reader: guard, owners, metered).
  Reader(fdds::DataReader* r, std::shared_ptr<EndpointListener> l, const WallClock* clock,
         FaultGate* faults)
      : r_(r), l_(std::move(l)), clock_(clock), faults_(faults), held_(std::make_shared<Held>()) {}
  // Takes every sample there is, in one batch (Fast DDS's take_next_sample walks the history
  // each call, which turns quadratic when a reader has a backlog), and calls f on each valid
  // one in order; returns how many. Loop samples first pass the process's fault injection
  // (fault_gate.h: dropped, or held until their time, then released by a later call, in
  // time order); a sample the input guard refuses (input_guard.h: bad numbers, steps or
  // vehicle) is counted and dropped, the service keeps its last good value; a sample of a
  // writer that does not own its vehicle (owner_arbiter.h) is dropped; the rest are metered
  // as the service gets them (link_meter.h). `max_samples`: take at most this many DDS samples
  // in one take (what came meanwhile waits for the next call): a reader whose samples come
  // as fast as f handles them then cannot keep the caller from its other readers.
  template <typename F>
  std::size_t take_each(F&& f, int max_samples = 0) {
    std::size_t n = 0;
    // Held samples that fell due go first: they came before anything taken now.
    if constexpr (is_stamped<Msg>::value) {
      if (!held_->empty()) {
        const long long now = FaultGate::steady_ns();
        while (!held_->empty() && held_->begin()->first <= now) {
          const HeldSample h = held_->begin()->second;
          held_->erase(held_->begin());
          const Msg* m = &h.m;
          n += deliver(&m, 1, h.instance, h.writer, f);
        }
      }
    }
    using Wire = typename wire_type<Msg>::type;  // Msg, or its sample set
    fdds::LoanableSequence<Wire> data;
    fdds::SampleInfoSeq infos;
    const int most = max_samples > 0 ? max_samples : fdds::LENGTH_UNLIMITED;
    while (r_->take(data, infos, most) == 0) {
      for (fdds::LoanableCollection::size_type i = 0; i < infos.length(); ++i) {
        if (!infos[i].valid_data) continue;
        const Wire& w = static_cast<const Wire&>(data[i]);
        if constexpr (has_set<Msg>::value) {
          n += handle(w.items().data(), w.items().size(), infos[i], f);
        } else if constexpr (is_stamped<Msg>::value) {
          n += handle(&w, 1, infos[i], f);
        } else {
          f(w);
          ++n;
        }
      }
      r_->return_loan(data, infos);
      if (max_samples > 0) break;
    }
    if constexpr (is_stamped<Msg>::value)
      if (!held_->empty() && faults_) faults_->note_due(held_->begin()->first);
    return n;
  }
  const EndpointStatus& status() const { return l_->status; }
  fdds::DataReader* raw() const { return r_; }
  // The DDS reader this takes from, after Node::renew replaced it, and the listener both have.
  void rebind(fdds::DataReader* r) { r_ = r; }
  fdds::DataReaderListener* listener() const { return l_.get(); }

 private:
  struct HeldSample {
    Msg m;
    LinkMeter::Handle instance, writer;
  };
  struct Refusal {
    unsigned vehicle;
    unsigned long long step;
    Rejection why;
  };
  // Samples held by the fault injection, by release time (steady ns; equal times in arrival
  // order), the latest release time held per vehicle; and the scratch lists of one set's way
  // through the chain (kept to spare an allocation per set).
  struct Held : std::multimap<long long, HeldSample> {
    std::unordered_map<unsigned, long long> latest;
    std::vector<const Msg*> go, pass;
    std::vector<Refusal> refused;
  };
  // The samples of one set as they came (or one lone sample): how many the service got. The
  // process's fault injection drops or holds some; the rest go on together.
  template <typename F>
  std::size_t handle(const Msg* items, std::size_t count, const fdds::SampleInfo& info, F& f) {
    auto& go = held_->go;
    go.clear();
    const bool faults = faults_ && faults_->active();
    // Held samples also hold back the ones behind them after the rules were cleared.
    if (!faults && held_->empty()) {
      for (std::size_t i = 0; i < count; ++i) go.push_back(&items[i]);
      return deliver(go.data(), go.size(), info.instance_handle, info.publication_handle, f);
    }
    const long long now = FaultGate::steady_ns();
    for (std::size_t i = 0; i < count; ++i) {
      const Msg& m = items[i];
      FaultDecision d;
      if (faults) {
        d = faults_->decide(l_->topic(), static_cast<int>(m.vehicle_id()));
        if (d.drop) continue;
      }
      long long due = now + static_cast<long long>(d.delay_s * 1e9);
      // Not ahead of a sample of its link held longer (a delay cleared or lowered since; the
      // rule's own jitter may reorder within its bound): a late sample stays late, never
      // overtaken and then refused as old by the service.
      if (const auto it = held_->latest.find(m.vehicle_id()); it != held_->latest.end())
        due = std::max(due, it->second - static_cast<long long>(d.reorder_s * 1e9));
      if (due > now) {
        held_->emplace(due, HeldSample{m, info.instance_handle, info.publication_handle});
        long long& latest = held_->latest[m.vehicle_id()];
        latest = std::max(latest, due);
        continue;
      }
      go.push_back(&items[i]);
    }
    return deliver(go.data(), go.size(), info.instance_handle, info.publication_handle, f);
  }
  // Samples that came together, from one writer in one instance: the input guard, the
  // ownership arbitration and the link meter each take their lock once for all of them, and
  // one receive time stands for all (they were taken at once); then the service gets the ones
  // that passed, in order, with no lock of the chain held.
  template <typename F>
  std::size_t deliver(const Msg* const* items, std::size_t count, const LinkMeter::Handle& instance,
                      const LinkMeter::Handle& writer, F& f) {
    if (count == 0) return 0;
    auto& pass = held_->pass;
    pass.clear();
    auto& refused = held_->refused;
    refused.clear();
    {
      LinkMeter::Pass meter(l_->meter);
      const long long recv_ns = l_->metered ? clock_->now_ns() : 0;
      const long long steady = has_strength<Msg>::value && l_->owners ? FaultGate::steady_ns() : 0;
      std::optional<typename OwnerArbiter<LinkMeter::Handle>::Pass> owners;
      if constexpr (has_strength<Msg>::value)
        if (l_->owners) owners.emplace(*l_->owners);
      for (std::size_t i = 0; i < count; ++i) {
        const Msg& m = *items[i];
        Rejection why{};
        bool first = false;
        if (!meter.admit(m.vehicle_id(), m.header().step(), content_of(m), &why, &first)) {
          if (first) refused.push_back({m.vehicle_id(), m.header().step(), why});
          continue;
        }
        if constexpr (has_strength<Msg>::value)
          if (owners &&
              !owners->accept(m.vehicle_id(), writer, static_cast<long>(m.strength()), steady))
            continue;
        if (l_->metered)
          meter.on_sample(m.vehicle_id(), static_cast<long>(m.header().step()),
                          m.header().send_time_ns(), recv_ns, instance, writer);
        pass.push_back(items[i]);
      }
    }
    for (const Refusal& r : refused) log_refusal(l_->topic(), r.vehicle, r.step, r.why);
    for (const Msg* m : pass) f(*m);
    return pass.size();
  }
  fdds::DataReader* r_ = nullptr;
  std::shared_ptr<EndpointListener> l_;
  const WallClock* clock_ = nullptr;
  FaultGate* faults_ = nullptr;
  std::shared_ptr<Held> held_;
};

}  // namespace quad::dds
