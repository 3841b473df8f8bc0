// The recording feed of one loop topic: the samples a process writes on the topic, collected
// per vehicle and sent to the monitor in batches on record_<topic>, in both time modes.
//
// Why: the monitor is outside the loop, yet a sample it reads per topic per step costs the
// loop a shared-memory push and a wake-up of the monitor's receive thread, on the same two
// cores the loop runs on (10 deliveries a step instead of 6 in lock-step; in real time the
// monitor, at normal priority beside the SCHED_FIFO loop, starved: docs/design.md,
// "Recording and flow control"). Batched, it costs one delivery per kRecordBatch steps per
// topic. The link timing the monitor shows is measured
// where it matters, by the loop's readers (link_meter.h, Node::report_links).
//
// A batch goes out when it holds kRecordBatch samples, at the vehicle's last step, and at
// finish(), so the recording is complete up to where the run ended. The vehicles' first
// batches are shorter by 0, 1, ..., kRecordBatch - 1 samples in the order they first come, so
// that a step sends the batches of 1/kRecordBatch of the vehicles, not all of them every
// kRecordBatch steps (a burst of a batch per vehicle and feed in one control period). Lock-step:
// late readers get the writer's history (durable), and the plant's flow control keeps the monitor
// within it. Real time: never blocks the loop (KEEP_LAST: a monitor that lags loses the oldest
// batches, which it counts as incomplete steps).
#pragma once

#include <spdlog/spdlog.h>

#include <chrono>
#include <string>

#include "Quad.h"
#include "quad/common/vehicle_slots.h"
#include "quad/dds/node.h"
#include "quad/runtime/service.h"

namespace quad::dds {

// Steps per batch. The plant's recorder window (kRecordWindow) must exceed a batch plus the
// recorder's progress interval (kRecordProgressEvery), or the plant would wait for a batch
// that only its own next steps can fill; and stay well inside the feeds' history (16 batches).
inline constexpr long kRecordProgressEvery = 32;  // steps between recorder_progress reports
inline constexpr long kRecordWindow = 96;         // steps the plant may run ahead of the recorder
inline constexpr unsigned kRecordBatch = 32;
static_assert(kRecordBatch <= quad_msgs::kRecordBatchMax, "IDL bound of the batch sequences");
static_assert(kRecordWindow > kRecordBatch + kRecordProgressEvery, "the plant would wait forever");
static_assert(kRecordWindow < 16 * kRecordBatch, "the recorder could fall out of the history");

template <typename Msg, typename Batch>
class RecordFeed {
 public:
  RecordFeed(Writer<Batch> w, long last_step, bool lockstep)
      : w_(std::move(w)), last_(last_step), lockstep_(lockstep) {}
  RecordFeed() = default;  // off: no writer, add() and finish() do nothing

  // Off in a run without a recorder (ServiceSetup::record_feeds).
  template <typename PubSubType>
  static RecordFeed make(Node& node, const std::string& topic, const ServiceSetup& S,
                         const std::string& topic_class = "record") {
    if (!S.record_feeds) return RecordFeed();
    return RecordFeed(node.writer<Batch, PubSubType>(topic, profile(S.mode, topic_class, true)),
                      S.last_step, S.mode == Mode::Lockstep);
  }

  // Call with every sample written on the loop topic, once per step (not with repeats).
  void add(const Msg& m) {
    if (!on()) return;
    Pending* p = pending_.find(m.vehicle_id());
    if (!p) {
      p = &pending_.emplace(m.vehicle_id(), Pending{});
      p->batch.vehicle_id(m.vehicle_id());
      p->batch.samples().reserve(kRecordBatch);
      p->size = kRecordBatch - static_cast<unsigned>(vehicles_++ % kRecordBatch);
    }
    Batch& b = p->batch;
    b.samples().push_back(m);
    if (b.samples().size() >= p->size || static_cast<long>(m.header().step()) >= last_) {
      flush(b);
      p->size = kRecordBatch;
    }
  }

  // End of the run: sends what is pending (a run stopped early), then waits until the
  // monitors acknowledged every batch, so that none is lost when this writer goes away (warns
  // after 5 s in lock-step when `finished`, 2 s otherwise). Lock-step flow control keeps a
  // live monitor within kRecordWindow steps, so its last batches are acknowledged at once; a
  // monitor silent for more (3 s) is no longer waited for by the plant either, and a dead one
  // stays matched (the participant lease is infinite: quad_qos.xml).
  void finish(bool finished) {
    if (!on()) return;
    for (auto& slot : pending_)
      if (!slot.value.batch.samples().empty()) flush(slot.value.batch);
    const auto timeout = lockstep_ && finished ? std::chrono::seconds(5) : std::chrono::seconds(2);
    if (w_.status().matched > 0 && !w_.wait_for_acks(timeout))
      spdlog::warn("recording feed: the monitor has not acknowledged every batch after {} s",
                   timeout.count());
  }

  // Monitors reading the feed.
  int matched() const { return on() ? w_.status().matched.load() : 0; }

 private:
  void flush(Batch& b) {
    w_.write(b);
    b.samples().clear();
  }
  struct Pending {
    Batch batch;
    unsigned size = kRecordBatch;  // the samples it goes out with
  };
  bool on() const { return w_.raw() != nullptr; }  // made with a writer
  Writer<Batch> w_;
  long last_ = 0;
  bool lockstep_ = true;
  VehicleSlots<Pending> pending_;  // by vehicle
  std::size_t vehicles_ = 0;       // given a first batch so far
};

}  // namespace quad::dds
