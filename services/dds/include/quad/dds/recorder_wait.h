// End of a lock-step run: a process that writes what the recorder records stays until the
// recorder has recorded every step of its vehicles (or no recorder is there, or a timeout),
// so that nothing in flight is dropped when its writers go away.
#pragma once

#include <chrono>
#include <map>
#include <vector>

#include <spdlog/spdlog.h>

#include "Quad.h"
#include "QuadPubSubTypes.h"
#include "quad/dds/node.h"
#include "quad/dds/service.h"

namespace quad::dds {

class RecorderWatch {
 public:
  RecorderWatch(Node& node, Mode mode)
      : reader_(node.reader<quad_msgs::RecorderProgress, quad_msgs::RecorderProgressPubSubType>(
            "recorder_progress", profile(mode, "config", false))),
        node_(node) {}

  // Lock-step runs that finished: waits until the recorder has every step of the process's
  // vehicles. Other runs: returns at once.
  void wait_at_end(const ServiceSetup& S, bool finished) {
    if (!finished || S.mode != Mode::Lockstep) return;
    std::vector<int> ids;
    for (const auto& v : S.vehicles) ids.push_back(v.id);
    wait_until_recorded(ids, S.last_step, std::chrono::seconds(60));
  }

  // Waits until the recorder reports `last_step` for each of `ids`; returns at once when no
  // recorder is matched, and after `timeout` with a warning.
  void wait_until_recorded(const std::vector<int>& ids, long last_step,
                           std::chrono::seconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    std::map<unsigned, long> seen;
    while (reader_.status().matched > 0 && !stop_requested()) {
      reader_.take_each([&](const quad_msgs::RecorderProgress& p) {
        seen[p.vehicle_id()] = std::max(seen[p.vehicle_id()], static_cast<long>(p.step()));
      });
      bool all = true;
      for (int id : ids) all &= seen[static_cast<unsigned>(id)] >= last_step;
      if (all) return;
      if (std::chrono::steady_clock::now() > until) {
        spdlog::warn("the recorder has not recorded every step after {} s; leaving",
                     timeout.count());
        return;
      }
      node_.wakeup().wait_for(std::chrono::milliseconds(20));
    }
  }

 private:
  Reader<quad_msgs::RecorderProgress> reader_;
  Node& node_;
};

}  // namespace quad::dds
