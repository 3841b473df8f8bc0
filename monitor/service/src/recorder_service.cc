#include "quad/monitor/recorder_service.h"

#include <algorithm>

namespace quad::monitor {

RecorderService::RecorderService(const roles::RoleSetup& setup, long window, long progress_every,
                                 Outputs out)
    : setup_(setup), progress_every_(progress_every), out_(std::move(out)) {
  for (const VehicleConfig& c : setup_.vehicles)
    vehicles_[static_cast<unsigned>(c.id)].assembler =
        SampleAssembler(setup_.lockstep() ? 0 : window);
}

RecorderService::VehicleRecord* RecorderService::touch(unsigned id) {
  auto it = vehicles_.find(id);
  if (it == vehicles_.end()) return nullptr;
  if (!it->second.touched) {
    it->second.touched = true;
    touched_.emplace_back(id, &it->second);
  }
  return &it->second;
}

void RecorderService::start() {
  if (!setup_.lockstep()) return;
  for (const auto& [id, v] : vehicles_) out_.progress(id, -1);
}

void RecorderService::on_truth(const roles::TruthSample& s) {
  if (VehicleRecord* v = touch(s.stamp.vehicle_id)) {
    started_ = true;
    v->assembler.add_truth(s.stamp.step, s.stamp.t, s.x, s.plant);
  }
}

void RecorderService::on_estimate(const roles::EstimateSample& s) {
  if (VehicleRecord* v = touch(s.stamp.vehicle_id))
    v->assembler.add_estimate(s.stamp.step, s.estimate);
}

void RecorderService::on_setpoint(const roles::SetpointSample& s) {
  if (VehicleRecord* v = touch(s.stamp.vehicle_id))
    v->assembler.add_setpoint(s.stamp.step, s.setpoint, s.reference);
}

void RecorderService::on_actuator(const roles::ActuatorSample& s) {
  if (VehicleRecord* v = touch(s.stamp.vehicle_id))
    v->assembler.add_actuator(s.stamp.step, s.output);
}

bool RecorderService::poll() {
  const long last = setup_.last_step;
  std::sort(touched_.begin(), touched_.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  for (auto& [id, record] : touched_) {
    VehicleRecord& v = *record;
    v.touched = false;
    for (const VehicleSample& s : v.assembler.pop_complete()) {
      out_.record(id, s);
      v.stats.add(s);
      if (v.first_written < 0) v.first_written = s.step;
      v.last_written = s.step;
    }
    if (setup_.lockstep() && (v.last_written - v.last_reported >= progress_every_ ||
                              (v.last_written >= last && v.last_reported < last))) {
      out_.progress(id, v.last_written);
      v.last_reported = v.last_written;
    }
    if (!v.done && v.last_written >= last) {
      v.done = true;
      ++done_;
    }
  }
  touched_.clear();
  return done();
}

unsigned RecorderService::stalled_feeds(std::int64_t steady_ns, std::int64_t after_ns) {
  if (!setup_.lockstep()) return 0;
  unsigned stalled = 0;
  for (auto& [id, v] : vehicles_) {
    const unsigned lacking = v.assembler.stalling_parts();
    const long step = v.assembler.oldest_pending();
    if (lacking == 0) {
      v.watched_step = -1;
    } else if (step != v.watched_step) {
      v.watched_step = step;
      v.watched_since = steady_ns;
    } else if (steady_ns - v.watched_since >= after_ns) {
      stalled |= lacking;
      v.watched_since = steady_ns;
    }
  }
  return stalled;
}

long RecorderService::dropped() const {
  long n = 0;
  for (const auto& [id, v] : vehicles_) n += v.assembler.dropped();
  return n;
}

}  // namespace quad::monitor
