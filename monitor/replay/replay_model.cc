#include "replay_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>

namespace quad {
namespace fs = std::filesystem;

double sim_time_at(const std::vector<LinkRow>& by_wall, long long wall_ns) {
  if (by_wall.empty()) return 0.0;
  const auto it = std::lower_bound(by_wall.begin(), by_wall.end(), wall_ns,
                                   [](const LinkRow& r, long long w) { return r.wall_ns < w; });
  if (it == by_wall.begin()) return it->t;
  if (it == by_wall.end()) return by_wall.back().t;
  const LinkRow& a = *(it - 1);
  const LinkRow& b = *it;
  if (b.wall_ns == a.wall_ns) return b.t;
  const double f =
      static_cast<double>(wall_ns - a.wall_ns) / static_cast<double>(b.wall_ns - a.wall_ns);
  return a.t + f * (b.t - a.t);
}

namespace {

// Below the heap's earliest step, a margin for the rounding of (newest - lateness) [s].
constexpr double kLatenessMargin = 1e-6;

}  // namespace

ReplayModel::ReplayModel(const fs::path& path)
    : file_(fs::is_directory(path) ? path / "run.mcap" : path) {
  if (!fs::is_regular_file(file_))
    throw std::runtime_error(file_.string() +
                             ": no such file (a run folder holds run.mcap unless its recorder "
                             "ran with --no-mcap)");
  // The first reading: what the run is, and how the steps are ordered in the file.
  std::vector<std::string> lines;
  std::vector<LinkRow> by_wall;  // (wall_ns, t) of each link report: the events' clock
  double newest = -std::numeric_limits<double>::infinity();
  dds::PlaybackSinks sinks;
  sinks.sample = [&](unsigned id, const VehicleSample& s) {
    if (!std::isfinite(s.t))
      throw mcap::ReadError(file_.string() + ": vehicle " + std::to_string(id) + "'s step " +
                            std::to_string(s.step) + " has a non-finite time");
    ++steps_;
    newest = std::max(newest, s.t);
    lateness_ = std::max(lateness_, newest - s.t);
  };
  sinks.link = [&](const LinkRow& r) {
    if (!by_wall.empty() && by_wall.back().wall_ns == r.wall_ns && by_wall.back().t == r.t) return;
    LinkRow k;
    k.wall_ns = r.wall_ns;
    k.t = r.t;
    by_wall.push_back(k);
  };
  sinks.event = [&](const std::string& j) { lines.push_back(j); };
  dds::McapPlayback playback(file_, sinks);
  while (playback.next()) {
  }
  const dds::PlaybackResult& res = playback.result();
  complete_ = res.read.finished;
  const auto meta = [&](const char* k) {
    const auto it = res.run.find(k);
    return it == res.run.end() ? std::string("?") : it->second;
  };
  scenario_ = meta("scenario");
  mode_ = meta("mode");
  for (const auto& [id, v] : res.vehicles) {
    ids_.push_back(id);
    dropped_ += v.dropped;
  }
  if (steps_ == 0)
    throw std::runtime_error(
        file_.string() + ": no vehicle's steps in it" +
        (res.read.finished ? std::string()
                           : " (the file stops at byte " + std::to_string(res.read.whole_bytes) +
                                 " of " + std::to_string(std::filesystem::file_size(file_)) +
                                 ", before its first whole chunk: cut, or its writer killed)"));
  t_end_ = newest;
  std::stable_sort(by_wall.begin(), by_wall.end(),
                   [](const LinkRow& a, const LinkRow& b) { return a.wall_ns < b.wall_ns; });
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const nlohmann::json j = nlohmann::json::parse(lines[i], nullptr, false);
    Event e{0.0, "", ""};
    bool ok = j.is_object();
    if (ok) {
      const auto wall = j.find("wall_ns"), text = j.find("event"), topic = j.find("topic");
      ok = wall != j.end() && wall->is_number_integer() && text != j.end() && text->is_string();
      if (ok) {
        e.t = sim_time_at(by_wall, wall->get<long long>());
        e.text = text->get<std::string>();
        if (topic != j.end() && topic->is_string()) e.topic = topic->get<std::string>();
      }
    }
    if (!ok)
      throw std::runtime_error(file_.string() + ": /events message " + std::to_string(i + 1) +
                               " is not an event log line: " + lines[i].substr(0, 80));
    events_.push_back(std::move(e));
  }
  std::stable_sort(events_.begin(), events_.end(),
                   [](const Event& a, const Event& b) { return a.t < b.t; });
  rebuild_to(t_end_);
}

void ReplayModel::restart() {
  monitor_ = std::make_unique<FleetMonitor>();
  for (unsigned id : ids_) monitor_->expect_vehicle(static_cast<int>(id));
  held_ = {};
  links_.clear();
  next_event_ = 0;
  wall_ns_ = 0;
  frontier_ = -std::numeric_limits<double>::infinity();
  file_done_ = false;
  dds::PlaybackSinks sinks;
  sinks.sample = [this](unsigned id, const VehicleSample& s) {
    held_.push({s.t, id, s});
    held_max_ = std::max(held_max_, held_.size());
    frontier_ = std::max(frontier_, s.t);
  };
  sinks.link = [this](const LinkRow& r) { links_.push_back(r); };
  playback_ = std::make_unique<dds::McapPlayback>(file_, sinks);
}

void ReplayModel::rebuild_to(double t) {
  if (restart_ || t < at_) {
    restart_ = true;  // until this rebuild has read what it needs without an error
    restart();
  }
  at_ = t;
  const double inf = std::numeric_limits<double>::infinity();
  for (;;) {
    // The next of the three in time; at equal times the steps first (a report or event at a
    // step's time came after it). A step earlier than every one held can still be in the file
    // ahead down to (newest read - lateness): read on until the next one is before that.
    const double ts = held_.empty() ? inf : held_.top().t;
    const double tl = links_.empty() ? inf : links_.front().t;
    const double te = next_event_ < events_.size() ? events_[next_event_].t : inf;
    const double next = std::min({ts, tl, te});
    if (!file_done_ && next >= frontier_ - lateness_ - kLatenessMargin) {
      file_done_ = !playback_->next();
      continue;
    }
    if (next > t) break;
    if (ts == next) {
      monitor_->add(static_cast<int>(held_.top().id), held_.top().sample);
      held_.pop();
    } else if (tl == next) {
      const LinkRow& r = links_.front();
      LinkStats st;
      st.samples = r.samples;
      st.rate_hz = r.rate_hz;
      st.age_s = 0.0;
      st.latency_p50_us = r.latency_p50_us;
      st.latency_p99_us = r.latency_p99_us;
      st.lost = r.lost;
      st.out_of_order = r.out_of_order;
      st.deadline_missed = r.deadline_missed;
      st.liveliness_lost = r.liveliness_lost;
      st.writer_changes = r.writer_changes;
      st.gap_max_s = r.gap_max_s;
      monitor_->report_link(r.topic, r.reader, static_cast<int>(r.vehicle), st, r.wall_ns);
      wall_ns_ = std::max(wall_ns_, r.wall_ns);
      links_.pop_front();
    } else {
      const Event& e = events_[next_event_++];
      monitor_->add_event(e.topic, e.text);
      // The plant's failsafe phases, as the live recorder takes them from plant_status:
      // "vehicle N: failsafe PHASE (... K so far)".
      unsigned id = 0;
      char phase[16] = {};
      if (e.topic == "plant_status" &&
          std::sscanf(e.text.c_str(), "vehicle %u: failsafe %15s", &id, phase) == 2) {
        const std::size_t so_far = e.text.rfind("; ");
        const long entries =
            so_far == std::string::npos ? 0 : std::atol(e.text.c_str() + so_far + 2);
        monitor_->set_failsafe(static_cast<int>(id), phase, entries);
      }
    }
  }
  restart_ = false;
}

double ReplayModel::seek(double t) {
  std::lock_guard<std::mutex> lock(mutex_);
  rebuild_to(std::clamp(std::isfinite(t) ? t : t_end_, 0.0, t_end_));
  return at_;
}

Snapshot ReplayModel::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return monitor_->snapshot(wall_ns_, at_ >= t_end_);
}

std::vector<SeriesPoint> ReplayModel::series(int id, double since) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return monitor_->series(id, since);
}

std::vector<FleetPoint> ReplayModel::fleet_series(std::size_t buckets) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return monitor_->fleet_series(buckets);
}

std::vector<LinkSeries> ReplayModel::link_series(int vehicle, double since) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return vehicle < 0 ? monitor_->timeline().fleet_links(since)
                     : monitor_->timeline().links(vehicle, since);
}

std::vector<Mark> ReplayModel::marks(double since) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return monitor_->timeline().marks(since);
}

nlohmann::json ReplayModel::info() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return {{"path", file_.string()},
          {"scenario", scenario_},
          {"mode", mode_},
          {"t_end", t_end_},
          {"at", at_},
          {"vehicles", ids_.size()},
          {"steps", steps_},
          {"complete", complete_},
          {"dropped_steps", dropped_},
          {"lateness_s", lateness_},
          {"held_steps_max", held_max_}};
}

}  // namespace quad
