// Node::report_links: the link_report topic (Quad.idl LinkReport), written from the main loop
// every 200 ms by each process that reads loop samples.
#include <spdlog/spdlog.h>

#include "QuadPubSubTypes.h"
#include "quad/dds/node.h"
#include "quad/dds/topics.h"

namespace quad::dds {

class LinkReporter {
 public:
  fdds::DataWriter* writer = nullptr;
  std::chrono::steady_clock::time_point last{};
  bool warned_truncated = false;
};

void Node::report_links(bool now, std::chrono::milliseconds period) {
  const auto t = std::chrono::steady_clock::now();
  if (link_reporter_ && !now && t - link_reporter_->last < period) return;
  std::vector<const EndpointListener*> metered;
  for (const auto& l : listeners_)
    if (l->metered) metered.push_back(l.get());
  if (metered.empty()) return;
  if (!link_reporter_) {
    link_reporter_ = std::make_shared<LinkReporter>();
    auto l = std::make_shared<EndpointListener>(topics::kLinkReport, nullptr, nullptr, &running_);
    listeners_.push_back(l);
    link_reporter_->writer =
        participant_->writer(topic_for<quad_msgs::LinkReportPubSubType>(topics::kLinkReport),
                             "config_writer", l.get(), 0.0);
  }
  link_reporter_->last = t;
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
