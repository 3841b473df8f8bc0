// The lock-step recording feed of one loop topic: the samples a process writes on the topic,
// collected per vehicle and sent to the monitor in batches on record_<topic>.
//
// Why: in lock-step the monitor is outside the loop, yet a sample it reads per topic per step
// costs the loop a shared-memory push and a wake-up of the monitor's receive thread, on the
// same two cores the loop runs on (10 deliveries a step instead of 6). Batched, it costs one
// delivery per kRecordBatch steps per topic. In real time the monitor reads the loop topics
// themselves (their timing is what it reports), and the feed is off.
//
// A batch goes out when it holds kRecordBatch samples and at the vehicle's last step, so the
// recording of a finished run is complete. Late readers get the writer's history (durable).
#pragma once

#include <chrono>
#include <map>
#include <string>

#include <spdlog/spdlog.h>

#include "Quad.h"
#include "quad/dds/node.h"
#include "quad/dds/service.h"

namespace quad::dds {

// Steps per batch. The plant's recorder window (kRecordWindow) must exceed a batch plus the
// recorder's progress interval (kRecordProgressEvery), or the plant would wait for a batch
// that only its own next steps can fill; and stay well inside the feeds' history (16 batches).
inline constexpr long kRecordProgressEvery = 32;  // steps between recorder_progress reports
inline constexpr long kRecordWindow = 96;          // steps the plant may run ahead of the recorder
inline constexpr unsigned kRecordBatch = 32;
static_assert(kRecordBatch <= quad_msgs::kRecordBatchMax, "IDL bound of the batch sequences");
static_assert(kRecordWindow > kRecordBatch + kRecordProgressEvery, "the plant would wait forever");
static_assert(kRecordWindow < 16 * kRecordBatch, "the recorder could fall out of the history");

template <typename Msg, typename Batch>
class RecordFeed {
 public:
  // Off (real time): add() does nothing.
  RecordFeed() = default;
  RecordFeed(Writer<Batch> w, long last_step) : w_(std::move(w)), on_(true), last_(last_step) {}

  template <typename PubSubType>
  static RecordFeed make(Node& node, const std::string& topic, const ServiceSetup& S,
                         const std::string& topic_class = "record") {
    if (S.mode != Mode::Lockstep) return RecordFeed();
    return RecordFeed(node.writer<Batch, PubSubType>(topic, profile(S.mode, topic_class, true)),
                      S.last_step);
  }

  // Call with every sample written on the loop topic, once per step (not with repeats).
  void add(const Msg& m) {
    if (!on_) return;
    Batch& b = pending_[m.vehicle_id()];
    b.vehicle_id(m.vehicle_id());
    b.samples().push_back(m);
    if (b.samples().size() >= kRecordBatch || static_cast<long>(m.header().step()) >= last_)
      flush(b);
  }

  // End of a lock-step run that finished: waits until the monitors acknowledged every batch,
  // so that none is lost when this writer goes away (warns after `timeout`).
  void wait_delivered(bool finished, std::chrono::milliseconds timeout = std::chrono::seconds(30)) {
    if (!on_ || !finished) return;
    if (!w_.wait_for_acks(timeout))
      spdlog::warn("recording feed: the monitor has not acknowledged every batch after {} s",
                   timeout.count() / 1000);
  }

  bool on() const { return on_; }
  // Monitors reading the feed (0 when off).
  int matched() const { return on_ ? w_.status().matched.load() : 0; }

 private:
  void flush(Batch& b) {
    w_.write(b);
    b.samples().clear();
  }
  Writer<Batch> w_;
  bool on_ = false;
  long last_ = 0;
  std::map<unsigned, Batch> pending_;
};

}  // namespace quad::dds
