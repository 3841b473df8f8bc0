#include "quad/scenario/deployment.h"

#include <arpa/inet.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "field.h"

namespace quad::launch {
namespace {

class Loader {
 public:
  explicit Loader(std::filesystem::path f) : file_(std::move(f)) {}
  [[noreturn]] void fail(const YAML::Node& n, const std::string& key,
                         const std::string& why) const {
    std::string where = file_.string();
    if (n && n.Mark().line >= 0) where += ":" + std::to_string(n.Mark().line + 1);
    throw DeploymentError(where + ": " + key + ": " + why);
  }
  void only(const YAML::Node& n, const std::string& key,
            const std::set<std::string>& allowed) const {
    if (!n.IsMap()) fail(n, key, "must be a mapping");
    for (const auto& kv : n) {
      const auto k = kv.first.as<std::string>();
      if (!allowed.count(k)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, key.empty() ? k : key + "." + k,
             "unknown key (expected one of " + list + ")");
      }
    }
  }
  std::string text(const YAML::Node& n, const std::string& key) const {
    if (!n || !n.IsScalar()) fail(n, key, "must be a text value");
    return n.as<std::string>();
  }
  const std::filesystem::path& file() const { return file_; }

 private:
  std::filesystem::path file_;
};

}  // namespace

const HostShare* Deployment::host(const std::string& name) const {
  for (const auto& h : hosts)
    if (h.name == name) return &h;
  return nullptr;
}

std::string Deployment::server_locator() const {
  return host(server_host)->address + ":" + std::to_string(server_port);
}

std::vector<std::string> Deployment::peer_addresses() const {
  std::vector<std::string> a;
  for (const auto& p : peers) a.push_back(host(p)->address);
  return a;
}

std::vector<int> vehicle_ids(const std::string& list, const std::vector<int>& known,
                             const std::string& what) {
  if (list == "all") return known;
  std::set<int> chosen;
  std::size_t pos = 0;
  while (true) {
    const std::size_t comma = list.find(',', pos);
    const std::string item =
        list.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    int a = -1, b = -1;
    char extra = 0;
    const int n = std::sscanf(item.c_str(), "%d-%d%c", &a, &b, &extra);
    if (n == 1) b = a;
    if ((n != 1 && n != 2) || a < 0 || b < a)
      throw DeploymentError(what + ": '" + item + "' is not an id or a range a-b (a <= b)");
    for (int id = a; id <= b; ++id) {
      if (std::find(known.begin(), known.end(), id) == known.end())
        throw DeploymentError(what + ": vehicle " + std::to_string(id) + " is not in the scenario");
      chosen.insert(id);
    }
    if (comma == std::string::npos) break;
    pos = comma + 1;
  }
  return {chosen.begin(), chosen.end()};
}

Deployment load_deployment(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::ostringstream text;
  if (!in || !(text << in.rdbuf()))
    throw DeploymentError(file.string() + ": cannot read the deployment file");
  return parse_deployment(text.str(), file);
}

namespace {
Deployment parse_checked(const std::string& text, const std::filesystem::path& file);
}

// Every check raises DeploymentError with its place; a yaml-cpp error from a node of the
// wrong kind that no check foresaw becomes one too.
Deployment parse_deployment(const std::string& text, const std::filesystem::path& file) {
  try {
    return parse_checked(text, file);
  } catch (const YAML::Exception& e) {
    throw DeploymentError(file.string() + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg +
                          " (a value or key of the wrong kind)");
  }
}

namespace {

Deployment parse_checked(const std::string& text, const std::filesystem::path& file) {
  Loader L(file);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw DeploymentError(file.string() + ":" + std::to_string(e.mark.line + 1) +
                          ": not valid YAML: " + e.msg);
  }
  if (const auto d = scenario_detail::exceeds_bounds(root))
    throw DeploymentError(file.string() + ":" + std::to_string(d->line) + ": " + d->message);
  if (const auto d = scenario_detail::find_duplicate_key(root))
    throw DeploymentError(file.string() + ":" + std::to_string(d->line) + ": " + d->message);
  L.only(root, "", {"scenario", "discovery", "transport", "security", "coordinator", "hosts"});
  Deployment d;
  d.file = file;
  if (!root["scenario"]) L.fail(root, "scenario", "missing (the scenario file to fly)");
  d.scenario = file.parent_path() / L.text(root["scenario"], "scenario");

  const YAML::Node hosts = root["hosts"];
  if (!hosts || !hosts.IsSequence() || hosts.size() == 0)
    L.fail(hosts ? hosts : root, "hosts", "must be a list of at least one host");
  const std::regex name_re("[A-Za-z0-9_.-]+");
  for (std::size_t i = 0; i < hosts.size(); ++i) {
    const YAML::Node h = hosts[i];
    const std::string key = "hosts[" + std::to_string(i) + "]";
    L.only(h, key, {"name", "address", "run", "vehicles"});
    HostShare s;
    s.line = h.Mark().line + 1;
    if (!h["name"]) L.fail(h, key, "missing key 'name'");
    s.name = L.text(h["name"], key + ".name");
    if (!std::regex_match(s.name, name_re))
      L.fail(h["name"], key + ".name", "'" + s.name + "': letters, digits, '_', '.', '-' only");
    if (d.host(s.name)) L.fail(h["name"], key + ".name", "host '" + s.name + "' given twice");
    if (!h["address"]) L.fail(h, key, "missing key 'address'");
    s.address = L.text(h["address"], key + ".address");
    in_addr a{};
    if (::inet_pton(AF_INET, s.address.c_str(), &a) != 1)
      L.fail(h["address"], key + ".address", "'" + s.address + "' is not an IPv4 address");
    if (!h["run"] || !h["run"].IsSequence())
      L.fail(h["run"] ? h["run"] : h, key + ".run",
             "must be a list of roles (" + host_roles_list() + ")");
    for (std::size_t r = 0; r < h["run"].size(); ++r) {
      const std::string name = L.text(h["run"][r], key + ".run[" + std::to_string(r) + "]");
      const std::optional<Role> role = parse_role(name);
      if (!role || std::find(kHostRoles.begin(), kHostRoles.end(), *role) == kHostRoles.end())
        L.fail(h["run"][r], key + ".run[" + std::to_string(r) + "]",
               "unknown role '" + name + "' (" + host_roles_list() + ")");
      if (std::find(s.roles.begin(), s.roles.end(), *role) != s.roles.end())
        L.fail(h["run"][r], key + ".run", "role '" + name + "' given twice");
      s.roles.push_back(*role);
    }
    if (h["vehicles"]) s.vehicles = L.text(h["vehicles"], key + ".vehicles");
    d.hosts.push_back(s);
  }

  const YAML::Node disc = root["discovery"];
  if (disc && disc.IsScalar()) {
    if (disc.as<std::string>() != "multicast")
      L.fail(disc, "discovery",
             "'" + disc.as<std::string>() +
                 "': multicast, {server: HOST, port: N} or {peers: [HOST, ...]}");
  } else if (disc) {
    L.only(disc, "discovery", {"server", "port", "peers"});
    if (disc["server"] && disc["peers"]) L.fail(disc, "discovery", "a server or peers, not both");
    if (disc["server"]) {
      d.discovery = Deployment::Discovery::Server;
      d.server_host = L.text(disc["server"], "discovery.server");
      if (!d.host(d.server_host))
        L.fail(disc["server"], "discovery.server", "unknown host '" + d.server_host + "'");
      if (disc["port"]) {
        try {
          d.server_port = disc["port"].as<int>();
        } catch (const YAML::Exception&) {
          L.fail(disc["port"], "discovery.port", "must be a whole number");
        }
        if (d.server_port < 1 || d.server_port > 65535)
          L.fail(disc["port"], "discovery.port", "must be in [1, 65535]");
      }
    } else if (disc["peers"]) {
      d.discovery = Deployment::Discovery::Peers;
      if (!disc["peers"].IsSequence() || disc["peers"].size() == 0)
        L.fail(disc["peers"], "discovery.peers", "must be a list of host names");
      for (std::size_t i = 0; i < disc["peers"].size(); ++i) {
        const std::string p =
            L.text(disc["peers"][i], "discovery.peers[" + std::to_string(i) + "]");
        if (!d.host(p))
          L.fail(disc["peers"][i], "discovery.peers[" + std::to_string(i) + "]",
                 "unknown host '" + p + "'");
        d.peers.push_back(p);
      }
    } else {
      L.fail(disc, "discovery", "needs 'server' or 'peers'");
    }
    if (disc["port"] && !disc["server"])
      L.fail(disc["port"], "discovery.port", "only with 'server'");
  }

  if (root["transport"]) {
    const std::string t = L.text(root["transport"], "transport");
    if (t != "udp" && t != "default")
      L.fail(root["transport"], "transport",
             "'" + t + "': udp (UDP only) or default (shared memory within a host)");
    d.udp_only = t == "udp";
  }

  std::map<Role, int> role_count;
  for (const auto& h : d.hosts)
    for (Role r : h.roles) ++role_count[r];
  for (Role r : {Role::Plant, Role::Observer, Role::Position, Role::Attitude})
    if (!role_count[r]) L.fail(hosts, "hosts", std::string("no host runs the ") + to_string(r));
  if (role_count[Role::Recorder] > 1)
    L.fail(hosts, "hosts", "one recorder at most (more monitors: start quad_recorder by hand)");
  for (const auto& h : d.hosts)
    if (h.vehicles != "all" && h.roles.size() == 1 && h.roles[0] == Role::Recorder)
      throw DeploymentError(
          file.string() + ":" + std::to_string(h.line) + ": hosts: " + h.name +
          ": the recorder records every vehicle ('vehicles' is for the loop's roles)");

  if (root["security"]) d.security = file.parent_path() / L.text(root["security"], "security");
  if (root["coordinator"]) {
    d.coordinator = L.text(root["coordinator"], "coordinator");
    if (!d.host(d.coordinator))
      L.fail(root["coordinator"], "coordinator", "unknown host '" + d.coordinator + "'");
  } else {
    for (const auto& h : d.hosts)
      if (std::find(h.roles.begin(), h.roles.end(), Role::Plant) != h.roles.end()) {
        d.coordinator = h.name;
        break;
      }
  }
  return d;
}
}  // namespace

void check_vehicles(const Deployment& d, const std::vector<int>& scenario_ids) {
  for (Role role : {Role::Plant, Role::Observer, Role::Position, Role::Attitude}) {
    std::map<int, std::string> served_by;
    for (const auto& h : d.hosts) {
      if (std::find(h.roles.begin(), h.roles.end(), role) == h.roles.end()) continue;
      const std::string what =
          d.file.string() + ":" + std::to_string(h.line) + ": hosts: " + h.name + ": vehicles";
      for (int id : vehicle_ids(h.vehicles, scenario_ids, what)) {
        auto [it, fresh] = served_by.emplace(id, h.name);
        if (!fresh)
          throw DeploymentError(what + ": vehicle " + std::to_string(id) + "'s " + to_string(role) +
                                " is run on both " + it->second + " and " + h.name);
      }
    }
    for (int id : scenario_ids)
      if (!served_by.count(id))
        throw DeploymentError(d.file.string() + ": hosts: no host runs vehicle " +
                              std::to_string(id) + "'s " + to_string(role));
  }
}

}  // namespace quad::launch
