#include "quad/monitor/mcap_playback.h"

#include <fastdds/rtps/common/SerializedPayload.h>

#include <algorithm>
#include <cstring>

#include "QuadPubSubTypes.h"
#include "quad/dds/codec.h"
#include "quad/dds/topics.h"
#include "quad/monitor/link_row.h"
#include "quad/monitor/sample_assembler.h"

namespace quad::dds {
namespace {

// Steps after which a step still incomplete is given up while reading (the file is in the
// order the recorder wrote it: a step's messages are at most a few batches apart).
constexpr long kWindowSteps = 4096;

// The message's CDR (encapsulation first, as DDS sends it) decoded as `Msg`.
template <typename PubSub, typename Msg>
Msg decode(const mcap::Message& m, const std::filesystem::path& path) {
  PubSub support;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(m.size));
  std::memcpy(payload.data, m.data, m.size);
  payload.length = static_cast<std::uint32_t>(m.size);
  Msg msg;
  bool ok = false;
  try {
    ok = support.deserialize(&payload, &msg);
  } catch (const std::exception&) {  // fastcdr throws on a buffer that ends too early
    ok = false;
  }
  if (!ok)
    throw mcap::ReadError(path.string() + ": " + m.channel->topic + " message " +
                          std::to_string(m.sequence) + " does not decode as its type");
  return msg;
}

// The topic of a per-vehicle channel "/vehicle_<id>/<topic>" ("" for any other channel).
std::string vehicle_topic(const std::string& channel) {
  const std::string prefix = "/vehicle_";
  if (channel.compare(0, prefix.size(), prefix) != 0) return "";
  const auto slash = channel.find('/', prefix.size());
  return slash == std::string::npos ? "" : channel.substr(slash + 1);
}

}  // namespace

struct McapPlayback::State {
  State(const std::filesystem::path& p, PlaybackSinks s)
      : path(p), sinks(std::move(s)), reader(p) {}
  std::filesystem::path path;
  PlaybackSinks sinks;
  mcap::Reader reader;
  PlaybackResult result;
  std::map<unsigned, SampleAssembler> vehicles;
  double sim_t = 0.0;  // the newest step's time so far, as the recorder's links.csv has it
  bool finished = false;

  SampleAssembler& at(unsigned id) { return vehicles.try_emplace(id, kWindowSteps).first->second; }
  void hand_out(unsigned id, std::vector<VehicleSample> samples) {
    result.vehicles[id].steps += static_cast<long>(samples.size());
    if (sinks.sample)
      for (const VehicleSample& s : samples) sinks.sample(id, s);
  }
  void message(const mcap::Message& m) {
    const std::string topic = vehicle_topic(m.channel->topic);
    if (topic == topics::kTruth) {
      const auto tr = decode<quad_msgs::TruthPubSubType, quad_msgs::Truth>(m, path);
      sim_t = std::max(sim_t, tr.header().t());
      const Stamp s = stamp_of(tr);
      at(s.vehicle_id).add_truth(s.step, s.t, from_truth(tr), plant_truth_of(tr));
      hand_out(s.vehicle_id, at(s.vehicle_id).pop_complete());
    } else if (topic == topics::kEstimate) {
      const auto e =
          estimate_sample(decode<quad_msgs::EstimatePubSubType, quad_msgs::Estimate>(m, path));
      at(e.stamp.vehicle_id).add_estimate(e.stamp.step, e.estimate);
      hand_out(e.stamp.vehicle_id, at(e.stamp.vehicle_id).pop_complete());
    } else if (topic == topics::kAttitudeSetpoint) {
      const auto sp = setpoint_sample(
          decode<quad_msgs::AttitudeSetpointPubSubType, quad_msgs::AttitudeSetpoint>(m, path));
      at(sp.stamp.vehicle_id).add_setpoint(sp.stamp.step, sp.setpoint, sp.reference);
      hand_out(sp.stamp.vehicle_id, at(sp.stamp.vehicle_id).pop_complete());
    } else if (topic == topics::kActuator) {
      const auto a =
          actuator_sample(decode<quad_msgs::ActuatorPubSubType, quad_msgs::Actuator>(m, path));
      at(a.stamp.vehicle_id).add_actuator(a.stamp.step, a.output);
      hand_out(a.stamp.vehicle_id, at(a.stamp.vehicle_id).pop_complete());
    } else if (m.channel->topic == "/links") {
      const auto r = decode<quad_msgs::LinkReportPubSubType, quad_msgs::LinkReport>(m, path);
      for (const quad_msgs::LinkEntry& e : r.links()) {
        ++result.link_rows;
        if (sinks.link) sinks.link(link_row(r, e, sim_t));
      }
    } else if (m.channel->topic == "/events") {
      ++result.events;
      if (sinks.event) sinks.event(std::string(reinterpret_cast<const char*>(m.data), m.size));
    }
    // measurement and the other control topics: not in the CSVs.
  }
};

McapPlayback::McapPlayback(const std::filesystem::path& path, PlaybackSinks sinks)
    : s_(std::make_unique<State>(path, std::move(sinks))) {}

McapPlayback::~McapPlayback() = default;

bool McapPlayback::next() {
  if (s_->finished) return false;
  if (s_->reader.next([this](const mcap::Message& m) { s_->message(m); })) return true;
  // The end: the steps still incomplete, then what the file said of the run.
  s_->finished = true;
  s_->result.read = s_->reader.result();
  for (auto& [id, a] : s_->vehicles) {
    s_->hand_out(id, a.pop_remaining());
    s_->result.vehicles[id].dropped = a.dropped();
  }
  for (const auto& [name, pairs] : s_->reader.metadata())
    if (name == "run") s_->result.run = pairs;
  return false;
}

const PlaybackResult& McapPlayback::result() const { return s_->result; }

PlaybackResult play_mcap(const std::filesystem::path& path, const PlaybackSinks& sinks) {
  McapPlayback playback(path, sinks);
  while (playback.next()) {
  }
  return playback.result();
}

}  // namespace quad::dds
