// What a reader sees of its input link, per vehicle (quad/monitor/link_health.h): every sample it
// takes (step gaps, send-to-take latency, rate, age) and its DDS status events, which name an
// instance or a writer and are mapped to vehicles here (a deadline miss names the instance,
// a sample set (sample_set.h), and counts on every vehicle seen in it;
// a liveliness loss names the writer, and counts on every vehicle that writer served last).
// Fed by Reader::take_each and by the reader's listener, on DDS threads; read by the
// process's link reports (Node::report_links). With a guard (quad/inputs/input_guard.h), samples
// are admitted or refused here first, and the refusals are counted per vehicle. Thread-safe.
#pragma once

#include <fastdds/rtps/common/InstanceHandle.h>

#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <utility>
#include <vector>

#include "quad/inputs/input_guard.h"
#include "quad/monitor/link_health.h"

namespace quad::dds {

class LinkMeter {
 public:
  using Handle = eprosima::fastrtps::rtps::InstanceHandle_t;

  // Checks every sample from now on (before the first one).
  void guard(const InputGuardParams& params, std::set<unsigned> known) {
    std::lock_guard<std::mutex> lock(mutex_);
    guard_ = std::make_unique<InputGuard>(params, std::move(known));
  }
  // Whether the service may have this sample (always, without a guard); a refusal is counted
  // and its kind given in `why`; `first` tells whether it is the vehicle's first of that kind.
  bool admit(unsigned vehicle, unsigned long long step, const SampleContent& content,
             Rejection* why, bool* first) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!guard_ || guard_->accept(vehicle, step, content, why)) return true;
    *first = guard_->rejected(vehicle)[*why] == 1;
    return false;
  }

  void on_sample(unsigned vehicle, long step, long long send_ns, long long recv_ns,
                 const Handle& instance, const Handle& writer) {
    std::lock_guard<std::mutex> lock(mutex_);
    LinkHealth& l = links_[vehicle];
    l.on_sample(step, send_ns, recv_ns);
    vehicles_of_[instance].insert(vehicle);
    auto w = writer_of_.find(vehicle);
    if (w == writer_of_.end()) {
      writer_of_.emplace(vehicle, writer);
    } else if (!(w->second == writer)) {
      w->second = writer;
      l.on_writer_change();
    }
  }
  void on_deadline_missed(const Handle& instance, long count) {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = vehicles_of_.find(instance);
    if (it != vehicles_of_.end())
      for (const unsigned v : it->second) links_[v].on_deadline_missed(count);
  }
  void on_liveliness_lost(const Handle& writer, long count) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& [vehicle, w] : writer_of_)
      if (w == writer) links_[vehicle].on_liveliness_lost(count);
  }
  // Every vehicle's link so far, by vehicle id.
  std::vector<std::pair<unsigned, LinkStats>> stats(long long now_ns) const {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<std::pair<unsigned, LinkStats>> out;
    out.reserve(links_.size());
    for (const auto& [vehicle, l] : links_) {
      out.emplace_back(vehicle, l.stats(now_ns));
      if (guard_) out.back().second.rejected = guard_->rejected(vehicle);
    }
    // Vehicles whose every sample was refused (an unknown id, say) have no link otherwise.
    if (guard_)
      for (const auto& [vehicle, counts] : guard_->rejected())
        if (links_.find(vehicle) == links_.end()) {
          LinkStats st;
          st.rejected = counts;
          out.emplace_back(vehicle, st);
        }
    return out;
  }

 private:
  mutable std::mutex mutex_;
  std::map<unsigned, LinkHealth> links_;
  std::map<Handle, std::set<unsigned>> vehicles_of_;  // instance -> its vehicles (a sample set's)
  std::map<unsigned, Handle> writer_of_;              // vehicle -> the writer of its latest sample
  std::unique_ptr<InputGuard> guard_;
};

}  // namespace quad::dds
