#include "quad/monitor/link_row.h"

namespace quad::dds {

LinkRow link_row(const quad_msgs::LinkReport& r, const quad_msgs::LinkEntry& e, double t) {
  LinkRow row;
  row.t = t;
  row.wall_ns = r.send_time_ns();
  row.topic = e.topic().to_string();
  row.reader = r.reader().to_string();
  row.vehicle = e.vehicle_id();
  row.samples = e.samples();
  row.rate_hz = e.rate_hz();
  row.latency_p50_us = e.latency_p50_us();
  row.latency_p99_us = e.latency_p99_us();
  row.lost = e.lost();
  row.out_of_order = e.out_of_order();
  row.deadline_missed = e.deadline_missed();
  row.liveliness_lost = e.liveliness_lost();
  row.writer_changes = e.writer_changes();
  for (long long n : e.rejected()) row.refused += n;
  row.gap_max_s = e.gap_max_s();
  return row;
}

}  // namespace quad::dds
