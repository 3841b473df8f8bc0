// A deployment file (YAML, deploy/deployments/*.yaml): which machine runs which processes of a
// scenario, and how their participants find each other. quad_launch --deploy FILE --host NAME
// starts NAME's share (deploy/launcher/launch_main.cc).
//
//   scenario: ../scenarios/fleet.yaml   # relative to this file
//   discovery: multicast                # or: {server: HOST, port: 11811}
//                                       # or: {peers: [HOST, ...]}
//   transport: udp                      # udp: UDP only; default: shared memory within a
//                                       # host, UDP across hosts (Fast DDS's choice)
//   security: ../security/run           # optional: DDS Security for the whole run (the folder
//                                       # deploy/security/make_security.sh made)
//   coordinator: HOST                   # publishes missions and faults (default: the first
//                                       # host that runs a plant)
//   hosts:
//     - name: plant-host                # [A-Za-z0-9_.-]+, unique
//       address: 198.18.0.1             # IPv4 address the others reach it at
//       run: [plant]                    # roles: plant, observer, position, attitude, recorder
//       vehicles: all                   # optional: "0,2,4-7" (default all); not for recorder
//
// Validated once at load: an unknown key, host or role, a vehicle served twice or by no
// process of a role, a role that no host runs (the recorder may be left out) or a second
// recorder each give one message naming the file, the line and the key.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "quad/scenario/role.h"

namespace quad::launch {

class DeploymentError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct HostShare {
  std::string name;
  std::string address;           // dotted IPv4
  std::vector<Role> roles;       // in the file's order
  std::string vehicles = "all";  // a --vehicles list
  int line = 0;                  // 1-based, for messages
};

struct Deployment {
  enum class Discovery { Multicast, Server, Peers };
  std::filesystem::path file;
  std::filesystem::path scenario;  // resolved against the file's folder
  Discovery discovery = Discovery::Multicast;
  std::string server_host;         // Discovery::Server: the host that runs it
  int server_port = 11811;         // [1, 65535]
  std::vector<std::string> peers;  // Discovery::Peers: host names
  bool udp_only = false;
  std::filesystem::path security;  // DDS Security folder, resolved against the file's; "" off
  std::string coordinator;
  std::vector<HostShare> hosts;

  const HostShare* host(const std::string& name) const;
  const HostShare& coordinator_host() const { return *host(coordinator); }
  // "198.18.0.1:11811" (Discovery::Server).
  std::string server_locator() const;
  // The addresses of the peers (Discovery::Peers).
  std::vector<std::string> peer_addresses() const;
};

// Loads and validates what the file alone can tell (check_vehicles needs the scenario).
Deployment load_deployment(const std::filesystem::path& file);
// The same from text; `file` names it in messages and anchors its relative paths.
Deployment parse_deployment(const std::string& text, const std::filesystem::path& file);
// Checks every role's vehicles against the scenario's ids: each served exactly once.
void check_vehicles(const Deployment& d, const std::vector<int>& scenario_ids);
// "all" or "0,2,4-7" -> ids (every id must be in `known`); throws DeploymentError with `what`.
std::vector<int> vehicle_ids(const std::string& list, const std::vector<int>& known,
                             const std::string& what);

}  // namespace quad::launch
