// The plant role (quad/roles/plant_service.h): lock-step stepping and its flow control,
// real-time ticks with the command held, the failsafe's transitions, refused commands,
// crashes and the digest; checked against the RigidBody and failsafe libraries directly.
#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <stdexcept>

#include "quad/plant/failsafe.h"
#include "quad/roles/plant_service.h"
#include "role_fixture.h"

using namespace quad;
using namespace quad::roles;
using namespace quad::roles::testing;

namespace {

using Stalled = std::function<bool(std::int64_t, std::int64_t)>;

struct Harness {
  explicit Harness(const RoleSetup& s, long window = 96, Stalled stalled = nullptr,
                   std::function<double(unsigned)> injected = nullptr)
      : setup(s),
        service(s, window,
                {[this](const MeasurementSample& m, const TruthSample& t) {
                   measurements.push_back(m);
                   truths.push_back(t);
                 },
                 [this](const PlantStatusSample& st) { status.push_back(st); }, log.sink(),
                 std::move(stalled), std::move(injected)}) {}
  RoleSetup setup;
  std::vector<MeasurementSample> measurements;
  std::vector<TruthSample> truths;
  std::vector<PlantStatusSample> status;
  EventLog log;
  PlantService service;
};

ActuatorSample act(long k, double thrust, unsigned id = 0) {
  ActuatorSample a;
  a.stamp = {id, k, 0.0};
  a.thrust = thrust;
  a.output.tau_B = Vec3(0.0, 0.001, 0.0);
  return a;
}

}  // namespace

TEST(PlantService, LockstepIntegratesStepKOnItsCommandAndPublishesKPlusOne) {
  Harness h(paper_setup(Mode::Lockstep, 1, 2));
  h.service.publish_all(0);
  ASSERT_EQ(h.measurements.size(), 1u);
  EXPECT_EQ(h.measurements[0].stamp.step, 0);
  EXPECT_FALSE(h.service.step(0, 0.0, 0));  // no command yet: nothing moves
  EXPECT_EQ(h.measurements.size(), 1u);

  h.service.on_actuator(act(0, 12.0), 0, 0);
  EXPECT_FALSE(h.service.step(0, 0.0, 0));
  ASSERT_EQ(h.measurements.size(), 2u);
  const VehicleConfig& c = h.setup.vehicles[0];
  const RigidBodyState x1 = RigidBody(c.plant).step(c.initial, {12.0, Vec3(0, 0.001, 0)}, 0.001);
  EXPECT_EQ(h.measurements[1].stamp.step, 1);
  EXPECT_DOUBLE_EQ(h.measurements[1].stamp.t, 0.001);
  EXPECT_EQ(h.truths[1].x.p_W, x1.p_W);
  EXPECT_EQ(h.truths[1].x.v_W, x1.v_W);
  EXPECT_EQ(h.truths[1].x.w_B, x1.w_B);

  h.service.on_actuator(act(1, 12.0), 0, 0);
  EXPECT_FALSE(h.service.step(0, 0.0, 0));
  h.service.on_actuator(act(2, 12.0), 0, 0);  // the last step's command: done, no step 3
  EXPECT_TRUE(h.service.step(0, 0.0, 0));
  EXPECT_EQ(h.measurements.size(), 3u);
  EXPECT_EQ(h.service.steps(), 2);
}

TEST(PlantService, TheMeasurementIsTheSensorsReadingAndTruthTheState) {
  // Ideal sensors: the state (without v), every channel fresh. A 250 Hz position (every 4
  // steps of 1 ms) with noise: the reading of SensorModel itself, held in between, fresh at
  // steps 0 and 4 only; truth stays the state.
  Harness ideal(paper_setup(Mode::Lockstep, 1, 10));
  ideal.service.publish_all(0);
  EXPECT_EQ(ideal.measurements[0].x.p_W, ideal.truths[0].x.p_W);
  EXPECT_EQ(ideal.measurements[0].x.v_W, Vec3::Zero());
  EXPECT_EQ(ideal.measurements[0].fresh, kFreshIdeal);

  RoleSetup s = paper_setup(Mode::Lockstep, 1, 10);
  s.vehicles[0].sensors.position.rate_hz = 250.0;
  s.vehicles[0].sensors.position.sigma = Vec3::Constant(0.01);
  Harness h(s);
  SensorModel reference(s.vehicles[0].sensors, 0.001, 0);
  h.service.publish_all(0);
  for (long k = 0; k < 6; ++k) {
    const SensorReading r = reference.sample(h.truths[static_cast<std::size_t>(k)].x);
    const MeasurementSample& m = h.measurements[static_cast<std::size_t>(k)];
    EXPECT_EQ(m.x.p_W, r.x.p_W) << "step " << k;
    EXPECT_EQ(m.fresh, r.fresh) << "step " << k;
    EXPECT_EQ((m.fresh & kFreshPosition) != 0, k % 4 == 0) << "step " << k;
    EXPECT_NE(m.x.p_W, h.truths[static_cast<std::size_t>(k)].x.p_W);  // noisy
    h.service.on_actuator(act(k, 9.8), 0, 0);
    h.service.step(0, 0.0, 0);
  }
}

TEST(PlantService, LockstepRefusesACommandOfAnotherStep) {
  Harness h(paper_setup(Mode::Lockstep));
  EXPECT_THROW(h.service.on_actuator(act(1, 9.8), 0, 0), std::runtime_error);
}

TEST(PlantService, ANonFiniteCommandIsRefusedAndTheLastGoodOneHeld) {
  Harness h(paper_setup(Mode::Realtime));
  h.service.on_actuator(act(0, 9.8), 0, 0);
  h.service.on_actuator(act(1, std::numeric_limits<double>::infinity()), 0, 0);
  ActuatorSample bad = act(2, 9.8);
  bad.output.tau_B.x() = std::numeric_limits<double>::quiet_NaN();
  h.service.on_actuator(bad, 0, 0);
  EXPECT_EQ(h.service.rejected_commands(), 2);
  EXPECT_EQ(h.log.count(Event::Level::Error), 1u);  // said once
  h.service.physics_tick(1 * kMs);
  const VehicleConfig& c = h.setup.vehicles[0];
  EXPECT_EQ(h.service.state(0).v_W,
            RigidBody(c.plant).step(c.initial, {9.8, Vec3(0, 0.001, 0)}, 0.001).v_W);
}

TEST(PlantService, LockstepFlowControlHoldsAVehicleAWindowAheadOfTheRecorder) {
  Harness h(paper_setup(Mode::Lockstep, 1, 1000), 4);
  h.service.on_progress("recorder", 0, -1, 0.0);  // nothing recorded yet
  h.service.publish_all(0);
  for (long k = 0; k < 10; ++k) {
    h.service.on_actuator(act(h.service.step_of(0), 9.8), 0, 0);
    h.service.step(1, 0.1, 0);
  }
  // May step while k - (-1) <= 4: steps 0..3 advance, the vehicle waits at step 4.
  EXPECT_EQ(h.service.step_of(0), 4);
  EXPECT_GT(h.service.deferred(), 0);
  h.service.on_progress("recorder", 0, 3, 0.2);  // recorded up to 3
  for (int i = 0; i < 10; ++i) {
    h.service.on_actuator(act(h.service.step_of(0), 9.8), 0, 0);
    h.service.step(1, 0.2, 0);
  }
  EXPECT_EQ(h.service.step_of(0), 8);  // k - 3 <= 4 up to k = 7, which steps to 8
  // A recorder silent for more than 3 s is no longer waited for.
  h.service.on_actuator(act(8, 9.8), 0, 0);
  h.service.step(1, 3.5, 0);
  EXPECT_EQ(h.service.step_of(0), 9);
  EXPECT_EQ(h.log.count(Event::Level::Warn), 1u);
}

TEST(PlantService, RealtimeHoldsTheCommandOverEveryTickUntilTheNextOne) {
  Harness h(paper_setup(Mode::Realtime));
  EXPECT_FALSE(h.service.loop_closed());
  h.service.physics_tick(1 * kMs);  // no command yet: at its initial state
  const VehicleConfig& c = h.setup.vehicles[0];
  EXPECT_EQ(h.service.state(0).p_W, c.initial.p_W);
  EXPECT_EQ(h.service.state(0).v_W, c.initial.v_W);

  h.service.on_actuator(act(0, 11.0), 1 * kMs, 0);
  EXPECT_TRUE(h.service.loop_closed());
  h.service.physics_tick(2 * kMs);
  h.service.physics_tick(3 * kMs);
  h.service.on_actuator(act(1, 8.0), 3 * kMs, 0);
  h.service.physics_tick(4 * kMs);
  const RigidBody body(c.plant);
  const double h_s = h.setup.realtime.physics_dt;
  RigidBodyState x = body.step(c.initial, {11.0, Vec3(0, 0.001, 0)}, h_s);
  x = body.step(x, {11.0, Vec3(0, 0.001, 0)}, h_s);
  x = body.step(x, {8.0, Vec3(0, 0.001, 0)}, h_s);
  EXPECT_EQ(h.service.state(0).p_W, x.p_W);
  EXPECT_EQ(h.service.state(0).v_W, x.v_W);

  h.service.publish_step(1, 0);
  ASSERT_EQ(h.measurements.size(), 1u);
  EXPECT_EQ(h.measurements[0].stamp.step, 1);
  EXPECT_DOUBLE_EQ(h.measurements[0].stamp.t, 0.002);
  EXPECT_EQ(physics_substeps(h.setup), 2);  // 2 ms control period of 1 ms ticks
}

TEST(PlantService, RealtimeFailsafeLevelsThenDescendsAndEndsOnAFreshCommand) {
  Harness h(paper_setup(Mode::Realtime));  // timeout 0.25 s, levelled 1 s
  h.service.on_actuator(act(0, 9.8), 0, 0);
  h.service.physics_tick(249 * kMs);  // under the 0.25 s timeout
  EXPECT_EQ(h.service.failsafe(0), FailsafePhase::Off);
  const RigidBodyState before = h.service.state(0);
  h.service.physics_tick(251 * kMs);
  EXPECT_EQ(h.service.failsafe(0), FailsafePhase::Level);
  // The step taken is the failsafe law's, on the plant's own state and parameters.
  const VehicleConfig& c = h.setup.vehicles[0];
  const RigidBodyInput u =
      failsafe_command(h.setup.realtime.failsafe, c.plant, before, FailsafePhase::Level);
  EXPECT_EQ(h.service.state(0).v_W, RigidBody(c.plant).step(before, u, 0.001).v_W);
  h.service.physics_tick(1300 * kMs);  // 1.3 s > 0.25 + 1 s
  EXPECT_EQ(h.service.failsafe(0), FailsafePhase::Descend);
  h.service.on_actuator(act(5, 9.8), 1301 * kMs, 0);
  h.service.physics_tick(1302 * kMs);
  EXPECT_EQ(h.service.failsafe(0), FailsafePhase::Off);

  ASSERT_EQ(h.status.size(), 3u);  // each phase change goes out
  EXPECT_EQ(h.status[0].phase, FailsafePhase::Level);
  EXPECT_NEAR(h.status[0].command_age_s, 0.251, 1e-12);
  EXPECT_EQ(h.status[1].phase, FailsafePhase::Descend);
  EXPECT_EQ(h.status[2].phase, FailsafePhase::Off);
  EXPECT_EQ(h.service.failsafe_entries(), 1);
  const PlantService::VehicleStatus st = h.service.vehicle_status().at(0);
  EXPECT_EQ(st.failsafe_entries, 1);
  EXPECT_EQ(st.failsafe_descents, 1);
  EXPECT_EQ(st.failsafe_exits, 1);
  EXPECT_NEAR(st.first_failsafe_age_s, 0.251, 1e-12);
  EXPECT_EQ(st.failsafe, FailsafePhase::Off);
}

namespace {

// Flies 2 real-time vehicles through control periods `from` to `to` (2 ticks of 1 ms each),
// the command of step j arriving 5 ms after its measurement (after tick 2 j + 5): over the
// default bound of 3.177 ms (three quarters of the paper vehicle's 4.236 ms margin).
void fly_commands_5ms_late(Harness& h, long from, long to) {
  if (from == 1)
    for (unsigned id = 0; id < 2; ++id) h.service.on_actuator(act(0, 9.8, id), 0, 0);
  for (long tick = 2 * from - 1; tick <= 2 * to; ++tick) {
    h.service.physics_tick(tick * kMs);
    if (tick % 2 == 1 && tick >= 5)
      for (unsigned id = 0; id < 2; ++id)
        h.service.on_actuator(act((tick - 5) / 2, 9.8, id), tick * kMs, 0);
    if (tick % 2 == 0) h.service.publish_step(tick / 2, 0);
  }
}

}  // namespace

TEST(PlantService, ALoopThatFellBehindHandsEveryVehicleToTheFailsafeForGood) {
  Harness h(paper_setup(Mode::Realtime, 2, 1000));
  fly_commands_5ms_late(h, 1, 49);  // a window of 0.1 s is 50 periods
  EXPECT_EQ(h.service.behind(), "");
  fly_commands_5ms_late(h, 50, 50);
  ASSERT_NE(h.service.behind(), "");
  EXPECT_EQ(h.service.behind_step(), 50);
  // At 0.1 s: the fleet is too much for the machine from the start, and the verdict says so.
  EXPECT_NE(h.service.behind().find("; from the start: 2 vehicle(s) at 500 Hz are more than "
                                    "this machine flies in real time"),
            std::string::npos)
      << h.service.behind();
  h.service.physics_tick(101 * kMs);  // the failsafe levels both, at once
  EXPECT_EQ(h.service.failsafe(0), FailsafePhase::Level);
  EXPECT_EQ(h.service.failsafe(1), FailsafePhase::Level);
  // A fresh command no longer takes a vehicle back: the failsafe keeps it.
  h.service.on_actuator(act(60, 9.8, 0), 101 * kMs, 0);
  h.service.physics_tick(102 * kMs);
  EXPECT_EQ(h.service.failsafe(0), FailsafePhase::Level);
  // Level for failsafe.level (1 s of ticks), then the descent.
  for (long tick = 103; tick <= 1103; ++tick) h.service.physics_tick(tick * kMs);
  EXPECT_EQ(h.service.failsafe(1), FailsafePhase::Descend);
}

TEST(PlantService, ADelayInjectedOnPurposeIsNotTheLoopFallingBehind) {
  // The same 5 ms, all of it put on the inner loop's links by a fault rule.
  Harness h(paper_setup(Mode::Realtime, 2, 1000), 96, nullptr, [](unsigned) { return 0.005; });
  fly_commands_5ms_late(h, 1, 100);
  EXPECT_EQ(h.service.behind(), "");
  EXPECT_EQ(h.service.failsafe(0), FailsafePhase::Off);
}

TEST(PlantService, CommandsLateThroughAMachineStallAreNotTheLoopFallingBehind) {
  // 2 vehicles, 100 periods of 2 ticks (1 ms); the measurement of step j sent at 2 j ms on the
  // wall clock. The stall watch saw the machine stalled between 10 and 150 ms; the commands
  // arriving then (odd ticks 11 to 151) come 5 ms after their measurement, the others 1 ms.
  // Counted, the 69 late periods would be a window of them; on their way through the stall,
  // they are left out.
  const auto fly = [](bool stall_seen) {
    Harness h(paper_setup(Mode::Realtime, 2, 1000), 96,
              [stall_seen](std::int64_t from, std::int64_t to) {
                return stall_seen && to >= 10 * kMs && from <= 150 * kMs;
              });
    for (unsigned id = 0; id < 2; ++id) h.service.on_actuator(act(0, 9.8, id), 0, 0);
    for (long tick = 1; tick <= 200; ++tick) {
      h.service.physics_tick(tick * kMs);
      const bool late = tick >= 11 && tick <= 151;
      if (tick % 2 == 1 && tick >= 5)
        for (unsigned id = 0; id < 2; ++id)
          h.service.on_actuator(act(late ? (tick - 5) / 2 : (tick - 1) / 2, 9.8, id), tick * kMs,
                                tick * kMs);
      if (tick % 2 == 0) h.service.publish_step(tick / 2, tick * kMs);
    }
    return std::make_pair(h.service.behind(), h.service.keeping().commands_in_stalls());
  };
  const auto [behind, in_stalls] = fly(true);
  EXPECT_EQ(behind, "");
  EXPECT_EQ(in_stalls, 2 * 69);  // steps 5 to 73 (3 and 4 came after 4's on-time command)
  // Without the stall watch's word, the same commands are a loop that fell behind.
  EXPECT_NE(fly(false).first, "");
}

TEST(PlantService, ACommandWhoseStepCameDueInAStallIsLeftOutThoughSentAfterIt) {
  // A plant stalled itself from 10 to 150 ms: it sends the measurements due then only after
  // (wall clock 151 ms on), catches its ticks up, and their commands come 5 ms late on its
  // simulated clock. Their way (sent to in) missed the stall; their due time did not.
  const auto fly = [](bool clock_known) {
    Harness h(paper_setup(Mode::Realtime, 2, 1000), 96, [](std::int64_t from, std::int64_t to) {
      return to >= 10 * kMs && from <= 150 * kMs;
    });
    if (clock_known) h.service.start_clock(0);
    for (unsigned id = 0; id < 2; ++id) h.service.on_actuator(act(0, 9.8, id), 0, 0);
    for (long tick = 1; tick <= 200; ++tick) {
      const std::int64_t wall = std::max(tick, 151L) * kMs;
      h.service.physics_tick(tick * kMs);
      const bool late = tick >= 11 && tick <= 151;
      if (tick % 2 == 1 && tick >= 5)
        for (unsigned id = 0; id < 2; ++id)
          h.service.on_actuator(act(late ? (tick - 5) / 2 : (tick - 1) / 2, 9.8, id), tick * kMs,
                                wall + kMs);
      if (tick % 2 == 0) h.service.publish_step(tick / 2, wall);
    }
    return h.service.behind();
  };
  EXPECT_EQ(fly(true), "");
  EXPECT_NE(fly(false), "");  // by the way alone, the loop fell behind
}

TEST(PlantService, ACommandOlderThanTheFailsafesTimeoutIsNotTheMachinesPace) {
  // A controller frozen and let go sends its backlog: commands 300 ms after their
  // measurement, past the failsafe's 0.25 s timeout, which handles that vehicle by itself.
  Harness h(paper_setup(Mode::Realtime, 1, 1000));
  h.service.on_actuator(act(0, 9.8), 0, 0);
  for (long k = 1; k <= 300; ++k) {
    h.service.physics_tick((2 * k - 1) * kMs);
    h.service.physics_tick(2 * k * kMs);
    if (k > 150)
      h.service.on_actuator(act(k - 150, 9.8), 2 * k * kMs, 0);  // 2 k ms - 2 (k - 150) ms
    h.service.publish_step(k, 0);
  }
  EXPECT_EQ(h.service.behind(), "");
  EXPECT_EQ(h.service.keeping().worst_late_share(), 0.0);
}

TEST(PlantService, TheCommandsAfterASilencePastTheFailsafesTimeoutAreNotTheMachinesPace) {
  // A controller restarted after 0.3 s of silence (or a cut link's backlog) catches up: 120
  // periods of commands 4 ms late (over the 3.18 ms bound, longer than a 50-period window),
  // then on time. Counted, they would be whole windows of late commands; they are not counted
  // until one is on time again.
  Harness h(paper_setup(Mode::Realtime, 2, 1000));
  fly_commands_5ms_late(h, 1, 1);                                               // in flight
  for (long tick = 3; tick <= 300; ++tick) h.service.physics_tick(tick * kMs);  // silent 0.3 s
  for (long k = 150; k <= 340; ++k) {
    const long step = k < 270 ? k - 2 : k;  // 2 ticks * 1 ms = 4 ms late, then on time
    for (unsigned id = 0; id < 2; ++id) h.service.on_actuator(act(step, 9.8, id), (2 * k) * kMs, 0);
    h.service.physics_tick((2 * k + 1) * kMs);
    h.service.physics_tick((2 * k + 2) * kMs);
    h.service.publish_step(k, 0);
  }
  EXPECT_EQ(h.service.behind(), "");
  EXPECT_EQ(h.service.keeping().worst_late_share(), 0.0);
}

TEST(PlantService, ACrashedVehicleIsHeldAtItsLastPlausibleState) {
  RoleSetup s = paper_setup(Mode::Realtime);
  s.vehicles[0].initial.w_B = Vec3(999.0, 0.0, 0.0);  // just inside the 1e3 rad/s bound
  Harness h(s);
  ActuatorSample a = act(0, 9.8);
  a.output.tau_B = Vec3(1e5, 0.0, 0.0);  // spins it past the bound in one tick
  h.service.on_actuator(a, 0, 0);
  h.service.physics_tick(1 * kMs);
  h.service.physics_tick(2 * kMs);
  EXPECT_EQ(h.service.crashed_vehicles(), 1);
  EXPECT_EQ(h.service.state(0).w_B, s.vehicles[0].initial.w_B);
  EXPECT_EQ(h.log.count(Event::Level::Error), 1u);
  ASSERT_EQ(h.service.crashes().size(), 1u);
  EXPECT_EQ(h.service.crashes()[0].rfind("vehicle 0 at step 0: body rate", 0), 0u)
      << h.service.crashes()[0];
}

TEST(PlantService, LockstepACrashedVehicleIsDoneAndTheOthersFlyToTheEnd) {
  RoleSetup s = paper_setup(Mode::Lockstep, 2, 3);
  s.vehicles[0].initial.w_B = Vec3(999.0, 0.0, 0.0);
  Harness h(s);
  h.service.publish_all(0);
  ActuatorSample spin = act(0, 9.8, 0);
  spin.output.tau_B = Vec3(1e5, 0.0, 0.0);  // 1e7 rad/s^2 over 1 ms: past the bound
  h.service.on_actuator(spin, 0, 0);
  h.service.on_actuator(act(0, 9.8, 1), 0, 0);
  EXPECT_FALSE(h.service.step(0, 0.0, 0));
  EXPECT_EQ(h.service.crashed_vehicles(), 1);
  EXPECT_EQ(h.service.step_of(0), 0);    // done at the step it crashed from
  ASSERT_EQ(h.measurements.size(), 3u);  // step 0 of both, step 1 of vehicle 1 only
  EXPECT_EQ(h.measurements[2].stamp.vehicle_id, 1u);
  // The loop waits for vehicle 1 alone: its commands of steps 1 to 3 end the run.
  for (long k = 1; k <= 3; ++k) {
    h.service.on_actuator(act(k, 9.8, 1), 0, 0);
    EXPECT_EQ(h.service.step(0, 0.0, 0), k == 3) << k;
  }
  EXPECT_EQ(h.service.waiting_for(), "nothing (every vehicle is done)");
}

TEST(PlantService, RealtimeACrashedVehicleIsPublishedNoMoreAndHasNoFailsafe) {
  RoleSetup s = paper_setup(Mode::Realtime, 2);
  s.vehicles[0].initial.w_B = Vec3(999.0, 0.0, 0.0);
  Harness h(s);
  ActuatorSample spin = act(0, 9.8, 0);
  spin.output.tau_B = Vec3(1e5, 0.0, 0.0);
  h.service.on_actuator(spin, 0, 0);
  h.service.on_actuator(act(0, 9.8, 1), 0, 0);
  h.service.physics_tick(1 * kMs);
  h.service.physics_tick(2 * kMs);
  h.service.publish_step(1, 0);
  ASSERT_EQ(h.measurements.size(), 1u);
  EXPECT_EQ(h.measurements[0].stamp.vehicle_id, 1u);
  h.service.physics_tick(300 * kMs);  // no command for 0.3 s: vehicle 1's failsafe only
  EXPECT_EQ(h.service.failsafe(0), FailsafePhase::Off);
  EXPECT_EQ(h.service.failsafe(1), FailsafePhase::Level);
}

TEST(PlantService, LockstepSaysWhatEachVehicleWaitsFor) {
  Harness h(paper_setup(Mode::Lockstep, 3, 1000), 2);
  h.service.on_progress("recorder", 0, -1, 0.0);
  h.service.on_progress("recorder", 1, 100, 0.0);
  h.service.on_progress("recorder", 2, 100, 0.0);
  h.service.publish_all(0);
  // Vehicle 0 is held by the recorder once 2 steps ahead; vehicle 1 gets commands; vehicle 2
  // none.
  for (int i = 0; i < 5; ++i) {
    for (unsigned id : {0u, 1u}) h.service.on_actuator(act(h.service.step_of(id), 9.8, id), 0, 0);
    h.service.step(1, 0.1, 0);
  }
  EXPECT_EQ(h.service.step_of(0), 2);
  EXPECT_EQ(h.service.step_of(1), 5);
  EXPECT_EQ(h.service.step_of(2), 0);
  EXPECT_EQ(h.service.total_steps(), 7);
  EXPECT_EQ(h.service.waiting_for(),
            "vehicle(s) 1 (step 5), 2 (step 0) wait for their actuator command (from the "
            "attitude controller); vehicle(s) 0 (step 2) wait for the recorders' progress "
            "(flow control)");
}

TEST(PlantService, TheDigestTellsTwoFlightsApartBitForBit) {
  const auto fly = [](double thrust) {
    Harness h(paper_setup(Mode::Lockstep, 2, 3));
    h.service.publish_all(0);
    for (long k = 0; k <= 3; ++k) {
      h.service.on_actuator(act(k, thrust, 0), 0, 0);
      h.service.on_actuator(act(k, 9.8, 1), 0, 0);
      h.service.step(0, 0.0, 0);
    }
    return h.service.digest();
  };
  EXPECT_EQ(fly(9.8), fly(9.8));
  EXPECT_NE(fly(9.8), fly(9.8 + 1e-12));
}

TEST(PlantService, TheLoopLatencyIsFromTheMeasurementSentToItsCommandIn) {
  Harness h(paper_setup(Mode::Lockstep));
  h.service.publish_all(1000000);  // sent at 1 ms (wall)
  h.service.on_actuator(act(0, 9.8), 0, 1250000);
  ASSERT_EQ(h.service.latencies_us().count(), 1);
  EXPECT_DOUBLE_EQ(h.service.latencies_us().max(), 250.0);
  EXPECT_DOUBLE_EQ(h.service.latencies_us().quantile(0.5), 250.0);  // min(bin centre, max)
}

TEST(PlantService, ALatencyOnWhoseWayTheMachineStalledIsKeptApart) {
  // The machine stalled from 2.1 to 2.3 ms (wall). Step 0 goes out at 1 ms, its command comes
  // at 1.25 ms: clear of it. Step 1 goes out at 2 ms, its command at 2.6 ms: over it.
  const auto stalled = [](std::int64_t from, std::int64_t to) {
    return from <= 2300000 && to >= 2100000;
  };
  Harness h(paper_setup(Mode::Lockstep, 1, 2), 96, stalled);
  h.service.publish_all(1000000);
  h.service.on_actuator(act(0, 9.8), 0, 1250000);
  h.service.step(0, 0.0, 2000000);  // publishes step 1 at 2 ms
  h.service.on_actuator(act(1, 9.8), 0, 2600000);
  EXPECT_EQ(h.service.latencies_us().count(), 2);
  EXPECT_DOUBLE_EQ(h.service.latencies_us().max(), 600.0);
  ASSERT_EQ(h.service.latencies_outside_stalls_us().count(), 1);
  EXPECT_DOUBLE_EQ(h.service.latencies_outside_stalls_us().max(), 250.0);
  // Without a stall watch, every latency is outside stalls.
  Harness none(paper_setup(Mode::Lockstep, 1, 2));
  none.service.publish_all(1000000);
  none.service.on_actuator(act(0, 9.8), 0, 1250000);
  EXPECT_EQ(none.service.latencies_outside_stalls_us().count(), 1);
}

TEST(LatencyHistogram, QuantilesToTheMicrosecondInConstantMemory) {
  LatencyHistogram h;
  for (int i = 1; i <= 1000; ++i) h.add(i + 0.25);  // 1.25 .. 1000.25 us
  h.add(250'000.0);                                 // beyond the bins: the last, and the max
  EXPECT_EQ(h.count(), 1001);
  // Rank floor(0.5 x 1000) = 500: the 501st smallest, 501.25, in bin [501, 502): 501.5.
  EXPECT_DOUBLE_EQ(h.quantile(0.5), 501.5);
  // Rank floor(0.99 x 1000) = 990: 991.25 -> 991.5.
  EXPECT_DOUBLE_EQ(h.quantile(0.99), 991.5);
  EXPECT_DOUBLE_EQ(h.quantile(1.0), 250'000.0);
  EXPECT_DOUBLE_EQ(h.max(), 250'000.0);
  h.add(std::numeric_limits<double>::quiet_NaN());  // ignored
  EXPECT_EQ(h.count(), 1001);
  EXPECT_EQ(LatencyHistogram().quantile(0.5), 0.0);
}

TEST(TickClock, CountsATickTakenMoreThanAPeriodLateAsAnOverrun) {
  TickClock c(0, 1 * kMs);
  EXPECT_EQ(c.advance(), 1 * kMs);
  c.taken(1 * kMs + 500000);  // half a period late: no overrun
  EXPECT_EQ(c.advance(), 2 * kMs);
  c.taken(4 * kMs);  // two periods late
  EXPECT_EQ(c.overruns(), 1);
  EXPECT_EQ(c.worst_ns(), 2 * kMs);
}
