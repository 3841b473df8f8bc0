// Typed readers (Node::reader): every sample (alone, or out of a sample set) through the
// stages of its chain (node.h, ReaderChain), in this order: the process's fault injection, the
// input guard, the ownership arbitration, the link meter; then to the service.
#pragma once

#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <map>
#include <memory>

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
  // as the service gets them (link_meter.h).
  template <typename F>
  std::size_t take_each(F&& f) {
    std::size_t n = 0;
    using Wire = typename wire_type<Msg>::type;  // Msg, or its sample set
    fdds::LoanableSequence<Wire> data;
    fdds::SampleInfoSeq infos;
    while (r_->take(data, infos) == 0) {
      for (fdds::LoanableCollection::size_type i = 0; i < infos.length(); ++i) {
        if (!infos[i].valid_data) continue;
        const Wire& w = static_cast<const Wire&>(data[i]);
        if constexpr (has_set<Msg>::value) {
          for (const Msg& m : w.items()) n += handle(m, infos[i], f);
        } else {
          n += handle(w, infos[i], f);
        }
      }
      r_->return_loan(data, infos);
    }
    if constexpr (is_stamped<Msg>::value) {
      if (!held_->empty()) {
        const long long now = FaultGate::steady_ns();
        while (!held_->empty() && held_->begin()->first <= now) {
          const HeldSample h = held_->begin()->second;
          held_->erase(held_->begin());
          if (deliver(h.m, h.instance, h.writer, f)) ++n;
        }
        if (!held_->empty() && faults_) faults_->note_due(held_->begin()->first);
      }
    }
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
  using Held = std::multimap<long long, HeldSample>;  // release time (steady ns) -> sample
  // One sample as it came (alone, or out of a set): 1 if the service got it.
  template <typename F>
  std::size_t handle(const Msg& m, const fdds::SampleInfo& info, F& f) {
    if constexpr (is_stamped<Msg>::value) {
      if (faults_ && faults_->active()) {
        const FaultDecision d = faults_->decide(l_->topic(), static_cast<int>(m.vehicle_id()));
        if (d.drop) return 0;
        if (d.delay_s > 0.0) {
          held_->emplace(FaultGate::steady_ns() + static_cast<long long>(d.delay_s * 1e9),
                         HeldSample{m, info.instance_handle, info.publication_handle});
          return 0;
        }
      }
      return deliver(m, info.instance_handle, info.publication_handle, f) ? 1 : 0;
    } else {
      f(m);
      return 1;
    }
  }
  template <typename F>
  bool deliver(const Msg& m, const LinkMeter::Handle& instance, const LinkMeter::Handle& writer,
               F& f) {
    Rejection why{};
    bool first = false;
    if (!l_->meter.admit(m.vehicle_id(), m.header().step(), content_of(m), &why, &first)) {
      if (first) log_refusal(l_->topic(), m.vehicle_id(), m.header().step(), why);
      return false;
    }
    if constexpr (has_strength<Msg>::value) {
      if (l_->owners && !l_->owners->accept(m.vehicle_id(), writer, static_cast<long>(m.strength()),
                                            FaultGate::steady_ns()))
        return false;
    }
    if (l_->metered)
      l_->meter.on_sample(m.vehicle_id(), static_cast<long>(m.header().step()),
                          m.header().send_time_ns(), clock_->now_ns(), instance, writer);
    f(m);
    return true;
  }
  fdds::DataReader* r_ = nullptr;
  std::shared_ptr<EndpointListener> l_;
  const WallClock* clock_ = nullptr;
  FaultGate* faults_ = nullptr;
  std::shared_ptr<Held> held_;
};

}  // namespace quad::dds
