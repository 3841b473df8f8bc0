// dds_probe: joins a DDS domain for a while and prints every remote reader and writer it
// discovers, with the name of the participant that owns it:
//   reader <topic> <participant name>
//   writer <topic> <participant name>
// Used by tests to check who reads what (e.g. that only the monitor reads `truth`), through
// real discovery.
#include <fastdds/rtps/builtin/data/ParticipantProxyData.h>
#include <fastdds/rtps/builtin/data/ReaderProxyData.h>
#include <fastdds/rtps/builtin/data/WriterProxyData.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <thread>

#include "quad/cli/cli.h"

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

class Probe : public fdds::DomainParticipantListener {
 public:
  void on_participant_discovery(fdds::DomainParticipant*,
                                rtps::ParticipantDiscoveryInfo&& info) override {
    std::lock_guard<std::mutex> lock(m_);
    names_[prefix(info.info.m_guid)] = info.info.m_participantName.to_string();
  }
  void on_subscriber_discovery(fdds::DomainParticipant*,
                               rtps::ReaderDiscoveryInfo&& info) override {
    if (info.status != rtps::ReaderDiscoveryInfo::DISCOVERED_READER) return;
    std::lock_guard<std::mutex> lock(m_);
    endpoints_.insert({"reader", info.info.topicName().to_string(), prefix(info.info.guid())});
  }
  void on_publisher_discovery(fdds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
    std::lock_guard<std::mutex> lock(m_);
    endpoints_.insert({"writer", info.info.topicName().to_string(), prefix(info.info.guid())});
  }
  void print() {
    std::lock_guard<std::mutex> lock(m_);
    for (const auto& e : endpoints_) {
      auto it = names_.find(e.owner);
      std::printf("%s %s %s\n", e.kind.c_str(), e.topic.c_str(),
                  it == names_.end() ? "?" : it->second.c_str());
    }
  }

 private:
  static std::string prefix(const rtps::GUID_t& g) {
    std::string s;
    for (auto b : g.guidPrefix.value) s += std::to_string(static_cast<int>(b)) + ".";
    return s;
  }
  struct Endpoint {
    std::string kind, topic, owner;
    bool operator<(const Endpoint& o) const {
      return std::tie(kind, topic, owner) < std::tie(o.kind, o.topic, o.owner);
    }
  };
  std::mutex m_;
  std::map<std::string, std::string> names_;
  std::set<Endpoint> endpoints_;
};

int main(int argc, char** argv) {
  CLI::App app{"dds_probe: lists the readers and writers discovered on a DDS domain."};
  int domain = 0;
  double seconds = 3.0;
  app.add_option("-D,--domain", domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("-t,--seconds", seconds, "how long to listen")
      ->check(quad::cli::range(0.001, 86400.0));
  quad::cli::add_version(app);
  if (const auto rc = quad::cli::parse(app, argc, argv)) return *rc;
  Probe probe;
  fdds::DomainParticipantQos qos;
  qos.name("dds_probe");
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipant* p = factory->create_participant(domain, qos, &probe);
  if (!p) {
    std::fprintf(stderr, "dds_probe: cannot create a participant on domain %d\n", domain);
    return 2;
  }
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  p->set_listener(nullptr);
  probe.print();
  factory->delete_participant(p);
  return 0;
}
