#include "scene_feed.h"

#include <cstring>

#include "quad/monitor/metrics.h"

namespace quad {

namespace {

monitor::SceneParams params(double hz) {
  monitor::SceneParams p;
  p.frame_period_s = 1.0 / hz;
  return p;
}

}  // namespace

SceneFeed::SceneFeed(const dds::ServiceSetup& S, double hz, dds::McapRecording& mcap)
    : scene_(params(hz)), mcap_(mcap), period_s_(1.0 / hz) {
  for (const VehicleConfig& v : S.vehicles) {
    monitor::VehicleLook look;
    if (v.rotors) look.arm_length = v.rotors->arm_length;
    look.trajectory = v.trajectory;
    look.duration = S.scenario.duration;
    scene_.add_vehicle(static_cast<unsigned>(v.id), look);
  }
}

void SceneFeed::write(const monitor::FleetScene::Message& m, std::uint64_t log_time) {
  const bool transform = std::strcmp(m.topic, monitor::kSceneTransforms) == 0;
  static const dds::McapRecording::Schema frame{"foxglove.FrameTransform", "jsonschema",
                                                monitor::frame_transform_schema()};
  static const dds::McapRecording::Schema update{"foxglove.SceneUpdate", "jsonschema",
                                                 monitor::scene_update_schema()};
  mcap_.write_json(m.topic, transform ? frame : update, m.json, log_time, m.key);
}

void SceneFeed::truth(const quad_msgs::Truth& m, std::uint64_t log_time) {
  const auto& p = m.p_W();
  const auto& v = m.v_W();
  const auto& q = m.q_WB();
  Quat q_WB;
  q_WB.eta = q[0];
  q_WB.eps = Vec3(q[1], q[2], q[3]);
  scene_.truth(m.vehicle_id(), m.header().t(), log_time, Vec3(p[0], p[1], p[2]),
               Vec3(v[0], v[1], v[2]), q_WB,
               [&](const monitor::FleetScene::Message& out) { write(out, log_time); });
}

void SceneFeed::sample(unsigned vehicle, const VehicleSample& s, std::uint64_t log_time) {
  double& next = next_errors_t_.try_emplace(vehicle, -1e300).first->second;
  if (s.t < next) return;
  next = monitor::next_frame_slot(s.t, period_s_);
  const SampleErrors e = errors(s);
  const std::string j = monitor::sample_errors_json(vehicle, s.step, s.t, e.err_p, e.err_p_obs,
                                                    e.err_v_obs, e.dq_eps);
  static const dds::McapRecording::Schema schema{"quad.SampleErrors", "jsonschema",
                                                 monitor::sample_errors_schema()};
  mcap_.write_json("/vehicle_" + std::to_string(vehicle) + "/errors", schema, j, log_time);
}

void SceneFeed::failsafe(unsigned vehicle, bool on, std::uint64_t log_time) {
  scene_.set_failsafe(vehicle, on, log_time,
                      [&](const monitor::FleetScene::Message& out) { write(out, log_time); });
}

}  // namespace quad
