// Node::report_links: the link_report topic (Quad.idl LinkReport), asked for by the main loop
// every 200 ms in each process that reads loop samples.
#include <pthread.h>
#include <sched.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "QuadPubSubTypes.h"
#include "quad/dds/node.h"
#include "quad/dds/topics.h"

namespace quad::dds {

// The reports are made on a thread of their own at normal scheduling: at a few hundred vehicles
// a report takes milliseconds (every link's latency percentiles), which on the loop's thread, or
// at its SCHED_FIFO priority, would delay steps. Only the final report is made by the caller.
class LinkReporter {
 public:
  fdds::DataWriter* writer = nullptr;
  std::chrono::steady_clock::time_point last{};
  bool warned_truncated = false;
  std::mutex mutex;
  std::condition_variable cv;
  bool due = false, stop = false;
  std::vector<const EndpointListener*> metered;  // the readers of the report due
  std::thread thread;
  ~LinkReporter() { finish(); }
  void finish() {
    {
      std::lock_guard<std::mutex> lock(mutex);
      stop = true;
    }
    cv.notify_one();
    if (thread.joinable()) thread.join();
  }
};

void Node::start_link_reports() {
  if (link_reporter_) return;
  if (std::none_of(listeners_.begin(), listeners_.end(),
                   [](const auto& l) { return l->metered.load(); }))
    return;
  link_reporter_ = std::make_shared<LinkReporter>();
  auto l = std::make_shared<EndpointListener>(topics::kLinkReport, nullptr, nullptr, &running_);
  listeners_.push_back(l);
  link_reporter_->writer =
      participant_->writer(topic_for<quad_msgs::LinkReportPubSubType>(topics::kLinkReport),
                           "config_writer", l.get(), 0.0);
}

void Node::stop_link_reports() {
  if (link_reporter_) link_reporter_->finish();
}

void Node::report_links(bool now, std::chrono::milliseconds period) {
  const auto t = std::chrono::steady_clock::now();
  if (link_reporter_ && !now && t - link_reporter_->last < period) return;
  start_link_reports();
  if (!link_reporter_) return;                   // no reader of loop samples
  std::vector<const EndpointListener*> metered;  // taken here: listeners_ is this thread's
  for (const auto& l : listeners_)
    if (l->metered) metered.push_back(l.get());
  link_reporter_->last = t;
  LinkReporter& rep = *link_reporter_;
  if (now) {  // the final counts: the thread stops first (one report at a time)
    rep.finish();
    write_link_report(metered);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(rep.mutex);
    if (rep.stop) return;
    rep.due = true;
    rep.metered = std::move(metered);
    if (!rep.thread.joinable())
      rep.thread = std::thread([this, &rep] {
        const sched_param normal{};
        pthread_setschedparam(pthread_self(), SCHED_OTHER, &normal);
        std::unique_lock<std::mutex> held(rep.mutex);
        while (true) {
          rep.cv.wait(held, [&] { return rep.due || rep.stop; });
          if (rep.stop) return;
          rep.due = false;
          const std::vector<const EndpointListener*> of = rep.metered;
          held.unlock();
          write_link_report(of);
          held.lock();
        }
      });
  }
  rep.cv.notify_one();
}

void Node::write_link_report(const std::vector<const EndpointListener*>& metered) {
  quad_msgs::LinkReport r;
  r.reader(options_.participant.name);
  const long long stamp = clock_.now_ns();
  r.send_time_ns(stamp);
  for (const EndpointListener* l : metered) {
    for (const auto& [vehicle, st] : l->meter.stats(stamp)) {
      if (r.links().size() >= quad_msgs::kLinkEntriesMax) {
        if (!link_reporter_->warned_truncated)
          spdlog::warn("link report: more than {} links; the rest are not reported",
                       quad_msgs::kLinkEntriesMax);
        link_reporter_->warned_truncated = true;
        break;
      }
      quad_msgs::LinkEntry e;
      e.topic(l->topic());
      e.vehicle_id(vehicle);
      e.samples(st.samples);
      e.rate_hz(st.rate_hz);
      e.age_s(st.age_s);
      e.latency_p50_us(st.latency_p50_us);
      e.latency_p99_us(st.latency_p99_us);
      e.lost(st.lost);
      e.out_of_order(st.out_of_order);
      e.deadline_missed(st.deadline_missed);
      e.liveliness_lost(st.liveliness_lost);
      e.writer_changes(st.writer_changes);
      e.gap_max_s(st.gap_max_s);
      for (int k = 0; k < kRejectionKinds; ++k) e.rejected()[k] = st.rejected.by_kind[k];
      r.links().push_back(e);
    }
  }
  if (!link_reporter_->writer->write(&r)) spdlog::warn("link report: cannot write");
}

}  // namespace quad::dds
