// A host's share of a deployment (deployment.h) beyond its processes: how its participants
// discover the others, the discovery server when the file puts it here, and, with --all, the
// launchers of the other hosts.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "children.h"
#include "quad/scenario/deployment.h"

namespace quad::launch {

// Discovery for this process and the children it starts: with a server, ROS_DISCOVERY_SERVER
// (Fast DDS makes every participant a client of it, unicast only); with peers, nothing here
// (the processes get --peers). Logs what it chose.
void set_discovery_environment(const Deployment& d);
// "--peers" and the addresses (peers discovery), or nothing.
std::vector<std::string> peer_arguments(const Deployment& d);
// With a discovery server on `host`: `fastdds discovery` as the first child (it runs until the
// launcher stops it at the end).
void add_discovery_server(const Deployment& d, const std::string& host,
                          const std::filesystem::path& out_dir, std::vector<Child>& children,
                          std::vector<int>& group_of);
// --all: the launchers of every other host, started through `remote` (a command prefix in
// which {host} and {address} are replaced: "ssh {address}", "ip netns exec ns-{host}"), with
// this launcher's arguments and --host NAME --stop-on-eof; each stops when its standard input
// closes, that is when this launcher exits, however it exits.
std::vector<Child> remote_launchers(const Deployment& d, const std::string& host,
                                    const std::string& remote, const std::vector<std::string>& args,
                                    const std::filesystem::path& out_dir);

}  // namespace quad::launch
