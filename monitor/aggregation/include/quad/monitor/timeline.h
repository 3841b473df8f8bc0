// The run's timeline for the dashboard's charts, on the errors' time axis (simulation time, as
// links.csv): every link's health at each of its reader's reports, and the events (fault
// changes, failsafe phases, liveliness lost, writer changes, restarts, refused samples) as
// marks. Fleet series combine a role's links over the vehicles so that 64 vehicles chart as a
// handful of lines. Pure: std only.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "quad/inputs/link_health.h"

namespace quad {

struct LinkPoint {
  double t = 0.0;  // the run's simulation time at the report [s]
  double p50_us = 0.0, p99_us = 0.0;
  // Of the steps due since the reader's previous report, the fraction that never came:
  // delta lost / (delta lost + delta samples); 0 when none were due.
  double loss = 0.0;
  long deadline_missed = 0;  // since the previous report
  long liveliness_lost = 0;  // since the previous report
};

struct LinkSeries {
  std::string topic, reader;  // reader: the process, or its role for a fleet series
  int vehicle = -1;           // -1: a fleet series (every vehicle of the role)
  std::vector<LinkPoint> points;
};

struct Mark {
  double t = 0.0;     // [s] simulation time
  std::string kind;   // fault, failsafe, liveliness, deadline, writer, refused, process, other
  std::string topic;  // the event log's topic
  std::string text;
};

// What kind of mark an event of `topic` with `text` is (event_log.h's topics and wording).
std::string mark_kind(const std::string& topic, const std::string& text);

// The role of a reading process: its name without a trailing "-<digits>" ("position-3" ->
// "position"), which is how the launcher names the processes of a role.
std::string role_of(const std::string& reader);

class Timeline {
 public:
  // At most `points_per_link` points a link and `marks` marks: beyond, the older half of the
  // points is thinned to every other one (the whole run stays, coarser at its start) and the
  // oldest marks go.
  explicit Timeline(std::size_t points_per_link = 1200, std::size_t marks = 4000)
      : cap_(points_per_link), mark_cap_(marks) {}

  // A reader's report of one link at simulation time `t` (cumulative counts, as LinkStats).
  void add_link(const std::string& topic, const std::string& reader, int vehicle, double t,
                const LinkStats& s);
  void add_mark(double t, const std::string& topic, const std::string& text);

  // The links of `vehicle` (-1: every link), each with its points after `since` [s].
  std::vector<LinkSeries> links(int vehicle, double since) const;
  // Per (topic, role), the worst link of the fleet at each report: the highest p50, p99 and
  // loss over the role's vehicles (each its latest report), deadline misses and liveliness
  // losses summed. Points after `since`.
  std::vector<LinkSeries> fleet_links(double since) const;
  // The marks after `since` [s], oldest first.
  std::vector<Mark> marks(double since) const;
  // The memory the points hold [bytes]: (cap + 1) points for each link and each fleet series,
  // reserved at its first point, so that the timeline's growth ends there.
  std::size_t point_bytes() const;

 private:
  struct Link {
    LinkStats last;
    bool seen = false;
    std::vector<LinkPoint> points;
  };
  struct Role {
    std::map<int, LinkPoint> latest;  // by vehicle: its last report
    std::vector<LinkPoint> points;
  };
  void push(std::vector<LinkPoint>& points, const LinkPoint& p) const;

  std::size_t cap_, mark_cap_;
  std::map<std::tuple<std::string, std::string, int>, Link> links_;
  std::map<std::pair<std::string, std::string>, Role> roles_;
  std::vector<Mark> marks_;
};

// Reduces `points` to at most `buckets` points over their time span: equal time buckets, each
// point the bucket's last time with the highest latency and loss in it (the chart keeps the
// peaks a pixel would hide) and its counts summed. Fewer points than buckets come back as
// they are.
std::vector<LinkPoint> downsample(const std::vector<LinkPoint>& points, std::size_t buckets);

}  // namespace quad
