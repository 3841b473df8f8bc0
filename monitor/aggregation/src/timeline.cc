#include "quad/monitor/timeline.h"

#include <algorithm>

#include "quad/monitor/time_buckets.h"

namespace quad {
namespace {

bool has(const std::string& text, const char* word) { return text.find(word) != std::string::npos; }

// Keeps `points` within `cap`: the older half thinned to every other point, in place, so that
// the vector keeps the capacity push gave it (a copy would double it at the next insert).
void thin(std::vector<LinkPoint>& points, std::size_t cap) {
  if (points.size() <= cap) return;
  const std::size_t half = points.size() / 2;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < half; i += 2) points[kept++] = points[i];
  points.erase(points.begin() + static_cast<std::ptrdiff_t>(kept),
               points.begin() + static_cast<std::ptrdiff_t>(half));
}

std::vector<LinkPoint> after(const std::vector<LinkPoint>& points, double since) {
  const auto it = std::upper_bound(points.begin(), points.end(), since,
                                   [](double v, const LinkPoint& p) { return v < p.t; });
  return {it, points.end()};
}

}  // namespace

std::string mark_kind(const std::string& topic, const std::string& text) {
  if (topic == "faults") return "fault";
  if (has(text, "failsafe")) return "failsafe";
  if (has(text, "liveliness")) return "liveliness";
  if (has(text, "deadline")) return "deadline";
  if (has(text, "another writer")) return "writer";
  if (has(text, "refused")) return "refused";
  if (has(text, "samples lost")) return "loss";
  if (topic == "process_ready" || has(text, "matched")) return "process";
  return "other";
}

std::string role_of(const std::string& reader) {
  std::size_t end = reader.size();
  while (end > 0 && reader[end - 1] >= '0' && reader[end - 1] <= '9') --end;
  if (end < reader.size() && end > 1 && reader[end - 1] == '-') return reader.substr(0, end - 1);
  return reader;
}

void Timeline::push(std::vector<LinkPoint>& points, const LinkPoint& p) const {
  // Room for the cap and the point over it that thinning removes, once: growth by doubling
  // would hold up to twice that (seen: 13 MiB instead of 7 for 128 links at the default cap).
  if (points.capacity() < cap_ + 1) points.reserve(cap_ + 1);
  // A report older than the newest point (a late reader) goes in its place in time.
  const auto it = std::upper_bound(points.begin(), points.end(), p.t,
                                   [](double v, const LinkPoint& q) { return v < q.t; });
  points.insert(it, p);
  thin(points, cap_);
}

void Timeline::add_link(const std::string& topic, const std::string& reader, int vehicle, double t,
                        const LinkStats& s) {
  Link& l = links_[{topic, reader, vehicle}];
  const LinkStats before = l.seen ? l.last : LinkStats{};
  const double lost = static_cast<double>(std::max(0L, s.lost - before.lost));
  const double came = static_cast<double>(std::max(0L, s.samples - before.samples));
  LinkPoint p;
  p.t = t;
  p.p50_us = s.latency_p50_us;
  p.p99_us = s.latency_p99_us;
  p.loss = lost + came > 0.0 ? lost / (lost + came) : 0.0;
  p.deadline_missed = std::max(0L, s.deadline_missed - before.deadline_missed);
  p.liveliness_lost = std::max(0L, s.liveliness_lost - before.liveliness_lost);
  l.last = s;
  l.seen = true;
  push(l.points, p);

  Role& r = roles_[{topic, role_of(reader)}];
  r.latest[vehicle] = p;
  LinkPoint worst;
  worst.t = t;
  for (const auto& [v, q] : r.latest) {
    worst.p50_us = std::max(worst.p50_us, q.p50_us);
    worst.p99_us = std::max(worst.p99_us, q.p99_us);
    worst.loss = std::max(worst.loss, q.loss);
  }
  // Counts: this report's, added to a point of the same time (the role's other vehicles in
  // one report of a process).
  worst.deadline_missed = p.deadline_missed;
  worst.liveliness_lost = p.liveliness_lost;
  if (!r.points.empty() && r.points.back().t == t) {
    worst.deadline_missed += r.points.back().deadline_missed;
    worst.liveliness_lost += r.points.back().liveliness_lost;
    r.points.back() = worst;
  } else {
    push(r.points, worst);
  }
}

std::size_t Timeline::point_bytes() const {
  std::size_t n = 0;
  for (const auto& [key, l] : links_) n += l.points.capacity();
  for (const auto& [key, r] : roles_) n += r.points.capacity();
  return n * sizeof(LinkPoint);
}

void Timeline::add_mark(double t, const std::string& topic, const std::string& text) {
  Mark m{t, mark_kind(topic, text), topic, text};
  const auto it = std::upper_bound(marks_.begin(), marks_.end(), t,
                                   [](double v, const Mark& q) { return v < q.t; });
  marks_.insert(it, std::move(m));
  if (marks_.size() > mark_cap_)
    marks_.erase(marks_.begin(), marks_.begin() + static_cast<std::ptrdiff_t>(mark_cap_ / 4));
}

std::vector<LinkSeries> Timeline::links(int vehicle, double since) const {
  std::vector<LinkSeries> out;
  for (const auto& [key, l] : links_) {
    const auto& [topic, reader, v] = key;
    if (vehicle >= 0 && v != vehicle) continue;
    out.push_back({topic, reader, v, after(l.points, since)});
  }
  return out;
}

std::vector<LinkSeries> Timeline::fleet_links(double since) const {
  std::vector<LinkSeries> out;
  for (const auto& [key, r] : roles_)
    out.push_back({key.first, key.second, -1, after(r.points, since)});
  return out;
}

std::vector<Mark> Timeline::marks(double since) const {
  const auto it = std::upper_bound(marks_.begin(), marks_.end(), since,
                                   [](double v, const Mark& q) { return v < q.t; });
  return {it, marks_.end()};
}

std::vector<LinkPoint> downsample(const std::vector<LinkPoint>& points, std::size_t buckets) {
  return reduce_to_buckets(points, buckets, [](LinkPoint& kept, const LinkPoint& p) {
    kept.t = p.t;
    kept.p50_us = std::max(kept.p50_us, p.p50_us);
    kept.p99_us = std::max(kept.p99_us, p.p99_us);
    kept.loss = std::max(kept.loss, p.loss);
    kept.deadline_missed += p.deadline_missed;
    kept.liveliness_lost += p.liveliness_lost;
  });
}

}  // namespace quad
