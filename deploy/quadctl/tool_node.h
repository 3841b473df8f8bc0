// The run a quadctl command addresses, and the DDS node it joins that run with for a moment.
#pragma once

#include <filesystem>
#include <string>

#include "quad/dds/node.h"
#include "quad/runtime/service.h"

namespace quad::quadctl {

struct Target {
  int domain = 0;
  std::string run_id = "*";  // the run addressed; "*": every run on the domain
  std::filesystem::path qos, security;
  double timeout_s = 10.0;  // for the launcher's answer, the first sample
  // The run's discovery (quad_launch --discovery): localhost, UDP on 127.0.0.1 only; network,
  // UDP on every network of the machine.
  std::string discovery = "localhost";
};

// UDP only, no shared memory: a process that joins a flying run must not make the loop's
// writers open a shared-memory port. Fast DDS 2.9 opens a peer's port at the first sample
// sent to it, in the writing thread, after a health check that sleeps a third of the port
// owner's healthy_check_timeout_ms (333 ms by default) when the port's idle listener has not
// woken since another process checked it (eProsima/Fast-DDS#6535): the loop writer, and the
// loop with it, stops that long (docs/operations.md, joining a flying run). On UDP, a run
// whose discovery is localhost is reached on 127.0.0.1 only, so the node is limited to it too.
inline dds::NodeOptions tool_node_options(const std::string& name, const Target& t) {
  dds::NodeOptions no;
  no.participant.domain = t.domain;
  no.participant.qos_file = t.qos.empty() ? dds::default_qos_file() : t.qos;
  no.participant.name = name;
  no.participant.security_dir = t.security;
  no.participant.security_role = "quadctl";
  no.participant.run_id = t.run_id;
  no.participant.udp_only = true;
  no.participant.localhost_only = t.discovery == "localhost";
  return no;
}

}  // namespace quad::quadctl
