// Writes the seed corpora of the message fuzz targets: typical samples of each loop type, in
// sample sets of one and two, serialised as Fast DDS sends them. Usage: fuzz_make_seeds CORPUS_DIR
// (its subfolders measurement/, estimate/, setpoint/, actuator/, mission/ are written).
#include <fastdds/rtps/common/SerializedPayload.h>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "QuadPubSubTypes.h"
#include "quad/dds/codec.h"
#include "quad/dds/sample_set.h"
#include "quad/loop/vehicle_loop.h"

namespace {

template <typename PubSubType, typename Msg>
void write(const std::filesystem::path& dir, const std::string& name, Msg m) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&m)());
  if (!type.serialize(&m, &payload)) throw std::runtime_error("cannot serialise " + name);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / name, std::ios::binary)
      .write(reinterpret_cast<const char*>(payload.data), payload.length);
}

// A set of one sample and one of two (vehicles 2 and 3), as the loop topics carry them.
template <typename Msg>
void write_sets(const std::filesystem::path& dir, const std::string& name, const Msg& m) {
  typename quad::dds::set_of<Msg>::type set;
  set.writer_id(0x5eed);
  set.items().push_back(m);
  write<typename quad::dds::set_of<Msg>::pubsub>(dir, name + ".bin", set);
  Msg other = m;
  other.vehicle_id(m.vehicle_id() + 1);
  set.items().push_back(other);
  write<typename quad::dds::set_of<Msg>::pubsub>(dir, name + "_two.bin", set);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace quad;
  if (argc != 2) {
    std::cerr << "usage: fuzz_make_seeds CORPUS_DIR\n";
    return 2;
  }
  const std::filesystem::path out = argv[1];
  const dds::Stamp stamp{2, 1000, 2.0};
  RigidBodyState x;
  x.p_W = Vec3(1.0, -0.5, 2.0);
  x.v_W = Vec3(0.1, 0.2, 0.0);
  x.w_B = Vec3(0.01, -0.02, 0.0);
  write_sets(out / "measurement", "hover", dds::to_measurement(stamp, x));
  Observer obs(ObserverParams{}, ObserverState{x.p_W, Vec3::Zero()});
  const ObserverOutput e = obs.output(x.p_W, rotation(x.Q_WB));
  write_sets(out / "estimate", "hover", dds::to_estimate(stamp, e));
  PositionController pos{PositionParams{}};
  const TrajectorySample ref = evaluate(paper_trajectory(), 2.0);
  const PositionOutput sp = pos.update(PositionInput{e, ref}, 0.002);
  write_sets(out / "setpoint", "paper", dds::to_setpoint(stamp, sp, ref));
  AttitudeController att{AttitudeParams{}};
  const AttitudeOutput a =
      att.update(AttitudeInput{x.Q_WB, x.w_B, sp.Q_d, sp.w_d_B, sp.w_d_dot_B}, 0.002);
  write_sets(out / "actuator", "paper", dds::to_actuator(stamp, sp.thrust, a));
  write<quad_msgs::MissionPubSubType>(out / "mission", "paper.bin",
                                      dds::to_mission(2, paper_trajectory(), 0.002, 20000, 1));
  TrajectorySpec eight;
  eight.kind = TrajectoryKind::FigureEight;
  eight.radius_x = 2.0;
  eight.radius_y = 1.0;
  eight.period = 12.0;
  write<quad_msgs::MissionPubSubType>(out / "mission", "figure_eight.bin",
                                      dds::to_mission(1, eight, 0.002, 20000, 1));
  std::cout << "seeds written to " << out << "\n";
  return 0;
}
