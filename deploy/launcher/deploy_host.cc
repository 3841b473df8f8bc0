#include "deploy_host.h"

#include <spdlog/spdlog.h>

#include <cstdlib>
#include <sstream>

namespace quad::launch {

void set_discovery_environment(const Deployment& d) {
  switch (d.discovery) {
    case Deployment::Discovery::Server:
      ::setenv("ROS_DISCOVERY_SERVER", d.server_locator().c_str(), 1);
      spdlog::info("discovery: server at {} (ROS_DISCOVERY_SERVER; every participant a client)",
                   d.server_locator());
      break;
    case Deployment::Discovery::Peers: {
      std::string list;
      for (const auto& a : d.peer_addresses()) list += (list.empty() ? "" : ", ") + a;
      spdlog::info("discovery: initial peers {}", list);
      break;
    }
    case Deployment::Discovery::Multicast:
      spdlog::info("discovery: multicast");
      break;
  }
}

std::vector<std::string> peer_arguments(const Deployment& d) {
  if (d.discovery != Deployment::Discovery::Peers) return {};
  std::string list;
  for (const auto& a : d.peer_addresses()) list += (list.empty() ? "" : ",") + a;
  return {"--peers", list};
}

void add_discovery_server(const Deployment& d, const std::string& host,
                          const std::filesystem::path& out_dir, std::vector<Child>& children,
                          std::vector<int>& group_of) {
  if (d.discovery != Deployment::Discovery::Server || d.server_host != host) return;
  Child c;
  c.role = Role::Discovery;
  c.name = "discovery";
  c.argv = {"fastdds", "discovery",           "-i", "0",
            "-l",      d.host(host)->address, "-p", std::to_string(d.server_port)};
  c.log = out_dir / "logs" / "discovery.log";
  children.insert(children.begin(), c);
  group_of.insert(group_of.begin(), 0);
}

std::vector<Child> remote_launchers(const Deployment& d, const std::string& host,
                                    const std::string& remote, const std::vector<std::string>& args,
                                    const std::filesystem::path& out_dir) {
  std::vector<Child> out;
  for (const auto& h : d.hosts) {
    if (h.name == host) continue;
    std::string prefix = remote;
    for (const auto& [key, value] :
         {std::pair<std::string, std::string>{"{host}", h.name}, {"{address}", h.address}})
      for (std::size_t at; (at = prefix.find(key)) != std::string::npos;)
        prefix.replace(at, key.size(), value);
    Child c;
    c.role = Role::Launcher;
    c.name = "launcher-" + h.name;
    std::istringstream words(prefix);
    for (std::string w; words >> w;) c.argv.push_back(w);
    c.argv.insert(c.argv.end(), args.begin(), args.end());
    c.argv.insert(c.argv.end(), {"--host", h.name, "--stop-on-eof"});
    c.log = out_dir / "logs" / ("launcher-" + h.name + ".log");
    c.stdin_pipe = true;
    out.push_back(c);
  }
  return out;
}

}  // namespace quad::launch
