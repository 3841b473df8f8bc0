#include "coordinator.h"

#include "QuadPubSubTypes.h"
#include "quad/dds/codec.h"
#include "quad/dds/topics.h"
#include "quad/runtime/service.h"

namespace quad::launch {
namespace {

dds::NodeOptions coordinator_node(const LaunchOptions& o, const LaunchConfig& c) {
  dds::NodeOptions n;
  dds::ParticipantOptions& p = n.participant;
  p.domain = o.domain;
  p.qos_file = c.qos;
  p.name = "launcher";
  p.transport_loss = o.transport_loss;
  p.transport_delay = o.transport_delay;
  p.security_dir = c.security;
  p.security_role = "launcher";
  p.run_id = c.run_id;
  p.localhost_only = c.localhost_only;
  // Sized as the role processes' (node_options in quad/runtime/service.h): it sends every
  // vehicle's mission at once to every mission reader.
  p.shm_segment_min = static_cast<std::uint32_t>(c.scenario.vehicles.size() * 65536);
  if (c.deployment) {
    p.udp_only = c.deployment->udp_only;
    if (c.deployment->discovery == Deployment::Discovery::Peers)
      p.initial_peers = c.deployment->peer_addresses();
  }
  n.clock_offset = o.clock_offset;
  return n;
}

}  // namespace

Coordinator::Coordinator(const LaunchOptions& o, const LaunchConfig& c)
    : node_(coordinator_node(o, c)) {
  auto mission = node_.writer<quad_msgs::Mission, quad_msgs::MissionPubSubType>(
      dds::topics::kMission, dds::profile(c.mode, "config", true));
  for (const auto& v : c.scenario.vehicles)
    mission.write(dds::to_mission(static_cast<unsigned>(v.id), v.trajectory,
                                  c.scenario.control_dt(c.mode), c.scenario.control_steps(c.mode),
                                  node_.clock().now_ns()));
  faults_.emplace(node_, c.scenario, c.mode);
}

}  // namespace quad::launch
