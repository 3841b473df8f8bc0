// A process's one DomainParticipant: the XML profiles it is made from, its transports (shared
// memory and UDP, UDP only, a lossy or delayed UDP), discovery (initial peers), DDS Security;
// and the DDS entities made on it by profile name. What a reader does with its samples is not
// here: that is the node's reader chain (node.h, reader.h).
#pragma once

#include <cstdint>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace quad::dds {

namespace fdds = eprosima::fastdds::dds;

struct ParticipantOptions {
  int domain = 0;                  // DDS domain id
  std::filesystem::path qos_file;  // XML profiles
  std::string profile = "quad_participant";
  std::string name;  // participant name (shown in discovery tools)
  // >= 0: UDP only, through a transport that drops this fraction of the datagrams it
  // receives (lossy_transport.h); < 0: the profile's transports.
  double transport_loss = -1.0;
  // > 0: UDP only too, every received datagram handed on this much later [s].
  double transport_delay = 0.0;
  // UDP only, no shared memory: a process whose SIGKILL others must survive (a hot standby's
  // primary). Killed while it holds a shared-memory port's lock, a process froze the other
  // writers to that port for about a second.
  bool udp_only = false;
  // Discovery by initial peers (IPv4 addresses; each stands for the first 32 participants of
  // the domain on that host), beside multicast: for networks without it.
  std::vector<std::string> initial_peers;
  // DDS Security (deploy/security/make_security.sh): the folder with the CA, the identities,
  // the governance and the permissions, and the role whose identity and permissions this
  // participant uses. Empty: no security.
  std::filesystem::path security_dir;
  std::string security_role;
  // The run this participant belongs to: every publisher and subscriber is in the DDS
  // partition "quad.<run_id>", so it never matches another run's endpoints on the domain; the
  // id is also announced (participant property quad.run_id), and a participant of another run
  // is logged once per run and counted. "*" (quadctl): every run's partition.
  std::string run_id = "default";
  // Discovery and UDP on the loopback interface only (and shared memory): participants on
  // other machines are neither found nor reached. Off for a deployment across machines.
  bool localhost_only = false;
  // At least this large a shared-memory segment [bytes] (0: the profile's). What a process
  // writes waits there until every local reader took it: a writer of many vehicles' sets,
  // read by a recorder that lags, overflows a small one (Fast DDS then invalidates buffers,
  // and readers lose samples).
  std::uint32_t shm_segment_min = 0;
};

// "quad.<run_id>": the partition of a run's endpoints.
std::string run_partition(const std::string& run_id);

class Participant {
 public:
  // Loads the XML profiles and creates the participant; throws DdsError naming the file or the
  // profile that failed.
  explicit Participant(const ParticipantOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  // The topic `name` of `type` (made once, then looked up).
  fdds::Topic* topic(const std::string& name, fdds::TypeSupport type);
  // Endpoints from a profile; `deadline_s` > 0 replaces the profile's deadline period [s].
  fdds::DataWriter* writer(fdds::Topic* t, const std::string& profile, fdds::DataWriterListener* l,
                           double deadline_s);
  fdds::DataReader* reader(fdds::Topic* t, const std::string& profile, fdds::DataReaderListener* l,
                           double deadline_s,
                           const fdds::StatusMask& mask = fdds::StatusMask::all());
  // Deletes `old` and creates a reader like it (topic, QoS, status mask; `listener`, its own) in
  // its place;
  // the new one matches the writers afresh, and a TRANSIENT_LOCAL writer sends it its history
  // again. For a reader that a writer stopped serving (Fast DDS 2.9 sometimes stops delivering
  // to a reliable late joiner). Throws DdsError when it cannot.
  fdds::DataReader* renew_reader(fdds::DataReader* old, fdds::DataReaderListener* listener);
  // A reader's liveliness lease [ns]; 0: infinite.
  static long long lease_ns(fdds::DataReader* r);
  // With a lossy or delayed UDP transport: datagrams received, dropped and handed on late so
  // far; nothing otherwise.
  struct TransportCounts {
    long received = 0, dropped = 0, delayed = 0;
  };
  std::optional<TransportCounts> transport_counts() const;
  // The writer_id of this process's sample sets: FNV-1a of the participant's GUID prefix.
  std::uint32_t writer_id() const { return writer_id_; }
  fdds::DomainParticipant* raw() const { return participant_; }
  // The other runs heard on the domain (their ids, in the order heard) and their participants.
  std::vector<std::string> other_runs() const;
  long other_run_participants() const;
  // The launchers and loop roles (plant, observer, position, attitude; participant property
  // quad.role) of this run id heard on the domain, each as "'<name>' (pid P on host H)"
  // (property quad.origin), in the order heard. Monitors, which join a run by its id, are not.
  std::vector<std::string> same_run_participants() const;

 private:
  ParticipantOptions options_;
  std::shared_ptr<struct LossyUdpDescriptor> lossy_;
  std::unique_ptr<class OtherRunsListener> other_runs_;
  fdds::DomainParticipant* participant_ = nullptr;
  fdds::Publisher* publisher_ = nullptr;
  fdds::Subscriber* subscriber_ = nullptr;
  std::uint32_t writer_id_ = 0;
};

}  // namespace quad::dds
