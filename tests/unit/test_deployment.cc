// Deployment files (quad/scenario/deployment.h): a valid file as written, and each kind of
// mistake with one message naming the file, the line and the key.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "quad/scenario/deployment.h"

using quad::launch::check_vehicles;
using quad::launch::Deployment;
using quad::launch::DeploymentError;
using quad::launch::load_deployment;

namespace {

std::filesystem::path write(const std::string& name, const std::string& text) {
  const auto p = std::filesystem::temp_directory_path() / ("quad_deploy_" + name + ".yaml");
  std::ofstream(p) << text;
  return p;
}

const std::string kHosts = R"(hosts:
  - name: a
    address: 198.18.0.1
    run: [plant]
  - name: b
    address: 198.18.0.2
    run: [observer, position, attitude]
  - name: c
    address: 198.18.0.3
    run: [recorder]
)";

// The message of loading `text` (with the three hosts above unless it has its own).
std::string error_of(const std::string& name, const std::string& text,
                     std::vector<int> ids = {0, 1}) {
  try {
    const Deployment d = load_deployment(write(name, text));
    check_vehicles(d, ids);
  } catch (const DeploymentError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Deployment, TheShippedExampleLoads) {
  const Deployment d =
      load_deployment(std::string(QUAD_SOURCE_DIR) + "/deploy/deployments/three_hosts.yaml");
  ASSERT_EQ(d.hosts.size(), 3u);
  EXPECT_EQ(d.discovery, Deployment::Discovery::Multicast);
  EXPECT_TRUE(d.udp_only);
  EXPECT_EQ(d.coordinator, "plant-host");  // the first host with a plant
  EXPECT_TRUE(std::filesystem::exists(d.scenario)) << d.scenario;
}

TEST(Deployment, TheTwoMachineExampleOfTheReadmeLoads) {
  const Deployment d =
      load_deployment(std::string(QUAD_SOURCE_DIR) + "/deploy/deployments/two_machines.yaml");
  ASSERT_EQ(d.hosts.size(), 2u);
  EXPECT_FALSE(d.udp_only);
  EXPECT_EQ(d.coordinator, "desk");
  check_vehicles(d, {0, 1, 2, 3, 4, 5, 6, 7});  // fleet.yaml's 8 vehicles, each served once
}

TEST(Deployment, ADiscoveryServerIsAtItsHostsAddress) {
  const Deployment d = load_deployment(
      write("server", "scenario: s.yaml\ndiscovery: {server: b, port: 11900}\n" + kHosts));
  EXPECT_EQ(d.discovery, Deployment::Discovery::Server);
  EXPECT_EQ(d.server_locator(), "198.18.0.2:11900");
  EXPECT_FALSE(d.udp_only);
}

TEST(Deployment, TheSecurityFolderIsRelativeToTheFile) {
  const auto f = write("security", "scenario: s.yaml\nsecurity: keys/run\n" + kHosts);
  EXPECT_EQ(load_deployment(f).security, f.parent_path() / "keys/run");
  EXPECT_TRUE(
      load_deployment(write("no_security", "scenario: s.yaml\n" + kHosts)).security.empty());
}

TEST(Deployment, PeersAreTheirHostsAddresses) {
  const Deployment d =
      load_deployment(write("peers", "scenario: s.yaml\ndiscovery: {peers: [a, c]}\n" + kHosts));
  EXPECT_EQ(d.peer_addresses(), (std::vector<std::string>{"198.18.0.1", "198.18.0.3"}));
}

TEST(Deployment, EachMistakeGetsOneMessageWithLineAndKey) {
  EXPECT_NE(error_of("unknown_key", "scenario: s.yaml\ncolour: red\n" + kHosts)
                .find(":2: colour: unknown key"),
            std::string::npos);
  EXPECT_NE(error_of("no_scenario", kHosts).find("scenario: missing"), std::string::npos);
  EXPECT_NE(error_of("bad_server", "scenario: s.yaml\ndiscovery: {server: z}\n" + kHosts)
                .find(":2: discovery.server: unknown host 'z'"),
            std::string::npos);
  EXPECT_NE(
      error_of(
          "bad_role",
          "scenario: s.yaml\nhosts:\n  - {name: a, address: 198.18.0.1, run: [plant, pilot]}\n")
          .find(":3: hosts[0].run[1]: unknown role 'pilot'"),
      std::string::npos);
  EXPECT_NE(error_of("bad_address",
                     "scenario: s.yaml\nhosts:\n  - {name: a, address: 198.18.0, run: [plant]}\n")
                .find("hosts[0].address: '198.18.0' is not an IPv4 address"),
            std::string::npos);
  EXPECT_NE(error_of("missing_role",
                     "scenario: s.yaml\nhosts:\n  - {name: a, address: 198.18.0.1, run: [plant, "
                     "observer, position]}\n")
                .find("no host runs the attitude"),
            std::string::npos);
  EXPECT_NE(error_of("twice_host", "scenario: s.yaml\n" + kHosts +
                                       "  - {name: a, address: 198.18.0.9, run: [plant]}\n")
                .find("host 'a' given twice"),
            std::string::npos);
  EXPECT_NE(error_of("bad_transport", "scenario: s.yaml\ntransport: tcp\n" + kHosts)
                .find(":2: transport: 'tcp'"),
            std::string::npos);
  EXPECT_NE(error_of("twice_key", "scenario: s.yaml\nscenario: t.yaml\n" + kHosts)
                .find("twice_key.yaml:2: key 'scenario' given twice (lines 1 and 2)"),
            std::string::npos);
  EXPECT_NE(error_of("bad_port", "scenario: s.yaml\ndiscovery: {server: b, port: 70000}\n" + kHosts)
                .find("discovery.port: must be in [1, 65535]"),
            std::string::npos);
}

TEST(Deployment, EveryVehicleOfEveryRoleIsServedExactlyOnce) {
  const std::string split =
      "scenario: s.yaml\nhosts:\n"
      "  - {name: a, address: 198.18.0.1, run: [plant, observer, position, attitude], vehicles: "
      "\"0\"}\n"
      "  - {name: b, address: 198.18.0.2, run: [plant, observer, position, attitude], vehicles: "
      "\"%\"}\n";
  const auto with = [&](const std::string& v) {
    std::string t = split;
    t.replace(t.find('%'), 1, v);
    return t;
  };
  EXPECT_EQ(error_of("split_ok", with("1")), "");
  EXPECT_NE(error_of("served_twice", with("0-1")).find("vehicle 0's plant is run on both a and b"),
            std::string::npos);
  EXPECT_NE(error_of("served_never", with("1"), {0, 1, 2}).find("no host runs vehicle 2's plant"),
            std::string::npos);
  EXPECT_NE(error_of("not_in_scenario", with("1,5")).find("vehicle 5 is not in the scenario"),
            std::string::npos);
}
