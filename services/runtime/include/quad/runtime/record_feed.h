// The recording feed of one loop topic: the samples a process writes on the topic, in batches
// of a group of its vehicles' consecutive steps (record_batcher.h), sent to the monitor on
// record_<topic>, in both time modes.
//
// Why: the monitor is outside the loop, yet a sample it reads per topic per step costs the
// loop a shared-memory push and a wake-up of the monitor's receive thread, on the same two
// cores the loop runs on (10 deliveries a step instead of 6 in lock-step; in real time the
// monitor, at normal priority beside the SCHED_FIFO loop, starved: docs/design.md,
// "Recording and flow control"). Batched, it costs one delivery per kRecordBatch steps per
// group of kRecordGroup vehicles and topic. The link timing the monitor shows is measured
// where it matters, by the loop's readers (link_meter.h, Node::report_links).
//
// A batch's key is the writer (its participant's writer_id, as the sample sets') and the
// group. Lock-step: late readers get the writer's history (durable), and the plant's flow
// control keeps the monitor within it. Real time: never blocks the loop (KEEP_LAST: a monitor
// that lags loses the oldest batches, which it counts as incomplete steps).
#pragma once

#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>

#include "Quad.h"
#include "quad/dds/node.h"
#include "quad/runtime/record_batcher.h"
#include "quad/runtime/service.h"

namespace quad::dds {

// The plant's recorder window (kRecordWindow) must exceed a batch plus the recorder's progress
// interval (kRecordProgressEvery), or the plant would wait for a batch that only its own next
// steps can fill; and stay well inside the feeds' history (16 batches).
inline constexpr long kRecordProgressEvery = 32;  // steps between recorder_progress reports
inline constexpr long kRecordWindow = 96;         // steps the plant may run ahead of the recorder
static_assert(kRecordBatch * kRecordGroup <= quad_msgs::kRecordBatchMax,
              "IDL bound of the batch sequences");
static_assert(kRecordWindow > kRecordBatch + kRecordProgressEvery, "the plant would wait forever");
static_assert(kRecordWindow < 16 * kRecordBatch, "the recorder could fall out of the history");

template <typename Msg, typename Batch>
class RecordFeed {
 public:
  RecordFeed(Writer<Batch> w, std::uint32_t writer_id, long last_step, bool lockstep)
      : feed_(std::make_unique<Feed>(std::move(w), writer_id, last_step)), lockstep_(lockstep) {}
  RecordFeed() = default;  // off: no writer, add() and finish() do nothing

  // Off in a run without a recorder (ServiceSetup::record_feeds).
  template <typename PubSubType>
  static RecordFeed make(Node& node, const std::string& topic, const ServiceSetup& S,
                         const std::string& topic_class = "record") {
    if (!S.record_feeds) return RecordFeed();
    return RecordFeed(node.writer<Batch, PubSubType>(topic, profile(S.mode, topic_class, true)),
                      node.participant().writer_id(), S.last_step, S.mode == Mode::Lockstep);
  }

  // Call with every sample written on the loop topic, once per step (not with repeats).
  void add(const Msg& m) {
    if (on()) feed_->batcher.add(m);
  }

  // End of the run: sends what is pending (a run stopped early), then waits until the
  // monitors acknowledged every batch, so that none is lost when this writer goes away (warns
  // after 5 s in lock-step when `finished`, 2 s otherwise). Lock-step flow control keeps a
  // live monitor within kRecordWindow steps, so its last batches are acknowledged at once; a
  // monitor silent for more (3 s) is no longer waited for by the plant either, and a dead one
  // stays matched (the participant lease is infinite: quad_qos.xml).
  void finish(bool finished) {
    if (!on()) return;
    feed_->batcher.flush_all();
    const auto timeout = lockstep_ && finished ? std::chrono::seconds(5) : std::chrono::seconds(2);
    if (feed_->w.status().matched > 0 && !feed_->w.wait_for_acks(timeout))
      spdlog::warn("recording feed: the monitor has not acknowledged every batch after {} s",
                   timeout.count());
  }

  // Monitors reading the feed.
  int matched() const { return on() ? feed_->w.status().matched.load() : 0; }

 private:
  // The writer and its batcher, at a fixed address (the batcher's sender points back here).
  struct Feed {
    Feed(Writer<Batch> writer, std::uint32_t writer_id, long last_step)
        : w(std::move(writer)),
          batcher(last_step, [this](unsigned group, std::vector<Msg>& samples) {
            batch.group(group);
            batch.samples().swap(samples);  // written without a copy; the capacity comes back
            try {
              w.write(batch);
            } catch (...) {
              batch.samples().swap(samples);
              throw;
            }
            batch.samples().swap(samples);
          }) {
      batch.writer_id(writer_id);
    }
    Writer<Batch> w;
    Batch batch;
    RecordBatcher<Msg> batcher;
  };
  bool on() const { return feed_ != nullptr; }  // made with a writer
  std::unique_ptr<Feed> feed_;
  bool lockstep_ = true;
};

}  // namespace quad::dds
