// quad_plant: the rigid-body plant, eqs. (1)-(2), as a DDS process, for a set of vehicles.
//
// Inputs:  actuator (T, tau of step k; per vehicle, the strongest writer heard within the
//          liveliness lease wins: owner_arbiter.h).
// Outputs: measurement (p, Q, w: never v) and truth (p, v, Q, w) of step k; record_truth
//          (truth in batches, for the monitor: record_feed.h); link_report; plant_status
//          (the failsafe's phase changes).
// Lock-step: publishes step k, integrates to k+1 once actuator_k is in (vehicle_loop.h,
// steps 1 and 6). Real time: integrates every realtime.physics_dt on the wall clock with the
// last command held, publishes every realtime.control_dt; a vehicle stays at its initial state
// until its first command arrives. A command older than realtime.failsafe.timeout hands the
// vehicle to the failsafe (quad/failsafe.h: level at hover, then a slow descent) until a fresh
// one arrives.
// Start: waits until its endpoints have matched (--expect) and the other processes are ready
// (--expect-ready, startup.h), so that every sample of step 0 on reaches its readers at once.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <array>
#include <chrono>
#include <map>
#include <thread>
#include <vector>

#include <spdlog/spdlog.h>

#include "QuadPubSubTypes.h"
#include "quad/dds/codec.h"
#include "quad/dds/main_loop.h"
#include "quad/dds/record_feed.h"
#include "quad/dds/record_flow.h"
#include "quad/crash.h"
#include "quad/failsafe.h"
#include "quad/dds/startup.h"
#include "quad/dds/topics.h"

using namespace quad;
using namespace quad::dds;

namespace {

struct Vehicle {
  Vehicle(const RigidBody& b, const RigidBodyState& x0) : body(b), x(x0) {}
  RigidBody body;
  RigidBodyState x;
  long k = 0;                    // step of x
  bool commanded = false;        // a command for step k arrived (lock-step) / ever (real time)
  RigidBodyInput u;              // held command
  long u_step = -1;
  bool done = false;
  std::array<long long, 64> sent_ns{};  // send time of the measurement of step k, at k % 64
  std::uint64_t digest = 1469598103934665603ULL;  // FNV-1a over the states published
  // Real time: the failsafe (quad/failsafe.h) on stale commands.
  std::chrono::steady_clock::time_point last_command{};
  FailsafePhase failsafe = FailsafePhase::Off;
  std::chrono::steady_clock::time_point failsafe_since{};
  long failsafe_entries = 0;
  bool crashed = false;          // its state left any flight's bounds (quad/crash.h): held
};

// Folds a state's numbers, bit for bit, into an FNV-1a digest: two lock-step runs flew the
// same trajectory exactly when their plants log the same digest (tests compare them with and
// without a monitor).
void fold(std::uint64_t& h, const RigidBodyState& x) {
  const double v[13] = {x.p_W.x(), x.p_W.y(), x.p_W.z(), x.v_W.x(), x.v_W.y(), x.v_W.z(),
                        x.Q_WB.eta, x.Q_WB.eps.x(), x.Q_WB.eps.y(), x.Q_WB.eps.z(),
                        x.w_B.x(), x.w_B.y(), x.w_B.z()};
  unsigned char bytes[sizeof v];
  std::memcpy(bytes, v, sizeof v);
  for (unsigned char b : bytes) h = (h ^ b) * 1099511628211ULL;
}

// One step of a vehicle's body; a state beyond any flight (quad/crash.h) is not taken: the
// vehicle has crashed, its last plausible state is held from then on, and it is said once.
void integrate(unsigned id, Vehicle& v, const RigidBodyInput& u, double dt, long& crashed) {
  if (v.crashed) return;
  const RigidBodyState next = v.body.step(v.x, u, dt);
  const std::string why = crash_reason(next);
  if (why.empty()) {
    v.x = next;
    return;
  }
  v.crashed = true;
  ++crashed;
  spdlog::error("vehicle {}: crashed at step {} ({}): its state is held from now on", id, v.k, why);
}

// p50, p99 and max of the loop latencies [us], as a log line.
std::string latency_report(std::vector<double> us) {
  if (us.empty()) return "no samples";
  std::sort(us.begin(), us.end());
  const auto q = [&](double f) { return us[static_cast<std::size_t>(f * (us.size() - 1))]; };
  char buf[160];
  std::snprintf(buf, sizeof buf, "p50 %.0f us, p99 %.0f us, max %.0f us over %zu", q(0.5),
                q(0.99), us.back(), us.size());
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"quad_plant: rigid-body quadrotor plant of eqs. (1)-(2) over DDS (measurement "
               "and truth from actuator)."};
  ServiceOptions opt;
  add_service_options(app, opt);
  int expect_ready = 0;
  app.add_option("--expect-ready", expect_ready,
                 "before step 0, wait until this many processes (services, monitors) have "
                 "announced on process_ready that all their endpoints matched")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  return run_process("plant", [&] {
    const ServiceSetup S = load_setup(opt);
    const bool lockstep = S.mode == Mode::Lockstep;
    const double deadline = S.deadline_s;
    Node node(node_options(opt, S, "plant"));
    if (S.mode == Mode::Realtime) node.watch_stalls(stall_threshold_s(S));  // stall_watch.h
    Startup startup(node, Startup::Role::Waits, opt.name_or("plant"));
    auto actuator = node.reader<quad_msgs::Actuator, quad_msgs::ActuatorPubSubType>(
        topics::kActuator, profile(S.mode, "actuator", false), deadline);
    auto measurement = node.writer<quad_msgs::Measurement, quad_msgs::MeasurementPubSubType>(
        topics::kMeasurement, profile(S.mode, "loop", true), deadline);
    auto truth = node.writer<quad_msgs::Truth, quad_msgs::TruthPubSubType>(
        topics::kTruth, profile(S.mode, "loop", true), deadline);
    auto truth_feed = RecordFeed<quad_msgs::Truth, quad_msgs::TruthBatch>::make<
        quad_msgs::TruthBatchPubSubType>(node, topics::kRecordTruth, S);
    // The monitors (they read the feed).
    const auto monitors = [&] { return truth_feed.matched(); };
    // Lock-step flow control (record_flow.h): a vehicle runs at most `kRecordWindow` steps
    // ahead of the slowest monitor recording it, so no monitor, which is outside the loop,
    // falls behind the writers' history and loses a step.
    RecordFlow flow(kRecordWindow, 3.0);
    const auto t_flow = std::chrono::steady_clock::now();
    const auto flow_now = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t_flow).count();
    };
    auto progress = node.reader<quad_msgs::RecorderProgress, quad_msgs::RecorderProgressPubSubType>(
        topics::kRecorderProgress, profile(S.mode, "config", false));
    long deferred = 0;  // times a vehicle waited for the recorder
    // Real time: the failsafe's phase changes, for the monitor.
    auto plant_status = node.writer<quad_msgs::PlantStatus, quad_msgs::PlantStatusPubSubType>(
        topics::kPlantStatus, profile(S.mode, "config", true));
    const FailsafeConfig& fs = S.scenario.realtime.failsafe;

    std::map<unsigned, Vehicle> vehicles;
    for (const auto& v : S.vehicles)
      vehicles.emplace(v.id, Vehicle(RigidBody(v.plant), v.initial));

    // Wait for the others (startup.h): own matches, then every process ready.
    spdlog::info("serving {} vehicle(s); waiting for matches and {} ready process(es)",
                 vehicles.size(), expect_ready);
    if (!startup.wait_matched(S) || !startup.wait_ready(expect_ready, S)) return 0;
    spdlog::info("matched; {} mode, {} steps of {} s", lockstep ? "lock-step" : "real-time",
                 S.last_step, S.control_dt);
    const auto t_run = std::chrono::steady_clock::now();

    std::vector<double> latency_us;  // measurement sent -> its actuator command in
    latency_us.reserve(static_cast<std::size_t>(S.last_step + 1) * vehicles.size());
    const auto publish = [&](unsigned id, Vehicle& v) {
      const Stamp s{id, v.k, static_cast<double>(v.k) * S.control_dt};
      // The loop's sample first: truth goes only to the recorder, off the critical path.
      const quad_msgs::Measurement m = to_measurement(s, v.x);
      v.sent_ns[static_cast<std::size_t>(v.k % 64)] = m.header().send_time_ns();
      measurement.write(m);
      const quad_msgs::Truth tr = to_truth(s, v.x);
      truth.write(tr);
      truth_feed.add(tr);
      fold(v.digest, v.x);
    };
    std::size_t done = 0;
    long rejected = 0;  // non-finite commands refused
    long crashed = 0;   // vehicles whose state left any flight's bounds (quad/crash.h)
    const auto take_commands = [&](bool strict) {
      actuator.take_each([&](const quad_msgs::Actuator& a) {
        auto it = vehicles.find(a.vehicle_id());
        if (it == vehicles.end()) return;
        Vehicle& v = it->second;
        const long k = static_cast<long>(a.header().step());
        if (k <= v.u_step) return;  // replayed or late
        // Never a NaN in the state: a non-finite command is refused, the last good one held.
        if (!std::isfinite(a.thrust()) || !std::isfinite(a.tau_B()[0]) ||
            !std::isfinite(a.tau_B()[1]) || !std::isfinite(a.tau_B()[2])) {
          if (rejected++ == 0)
            spdlog::error("vehicle {}: non-finite actuator command at step {} refused (holding "
                          "the last good one; counted in rejected_commands)", a.vehicle_id(), k);
          return;
        }
        if (strict && k != v.k)
          throw std::runtime_error("vehicle " + std::to_string(a.vehicle_id()) +
                                   ": actuator step " + std::to_string(k) + " at plant step " +
                                   std::to_string(v.k));
        v.u = {a.thrust(), Vec3(a.tau_B()[0], a.tau_B()[1], a.tau_B()[2])};
        if (v.k - k < 64) {
          const double us =
              1e-3 * static_cast<double>(now_ns() - v.sent_ns[static_cast<std::size_t>(k % 64)]);
          latency_us.push_back(us);
          if (us > 2000.0) spdlog::debug("vehicle {}: step {} command after {:.0f} us", a.vehicle_id(), k, us);
        }
        v.u_step = k;
        v.commanded = true;
        v.last_command = std::chrono::steady_clock::now();
      });
    };

    bool finished = false;
    if (lockstep) {
      node.set_running(true);
      for (auto& [id, v] : vehicles) publish(id, v);
      node.flush_sets();  // step 0 of every vehicle, in one sample per topic (sample_set.h)
      finished = run_until_done(node, [&] {
        measurement.resend_to_new_readers();  // a reader that matched late gets the latest
        truth.resend_to_new_readers();  // a reader that matched late gets the latest
        take_commands(true);
        const double now_s = flow_now();
        progress.take_each([&](const quad_msgs::RecorderProgress& p) {
          flow.report(p.monitor().to_string(), p.vehicle_id(), static_cast<long>(p.step()), now_s);
        });
        const int matched_monitors = monitors();
        for (auto& [id, v] : vehicles) {
          if (v.done || !v.commanded) continue;
          if (!flow.may_step(id, v.k, matched_monitors, now_s)) {
            ++deferred;
            continue;  // let it catch up
          }
          v.commanded = false;
          if (v.k >= S.last_step) {  // actuator of the last step is in: this vehicle is done
            v.done = true;
            ++done;
            continue;
          }
          integrate(id, v, v.u, S.control_dt, crashed);
          ++v.k;
          publish(id, v);
        }
        for (const std::string& e : flow.take_events()) spdlog::warn("recording flow control: {}", e);
        return done == vehicles.size();
      });
    } else {
      const double h = S.scenario.realtime.physics_dt;
      const long substeps = std::lround(S.control_dt / h);
      long overruns = 0;
      std::chrono::steady_clock::duration worst{0};  // the latest a physics step started
      auto next = std::chrono::steady_clock::now();
      const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(h));
      // Close the loop before the clock starts: step 0 goes out every control period until
      // every vehicle's command for it is in (a reader that matched late gets a repeat), so no
      // controller runs against a plant that is not yet listening.
      const auto t_close = std::chrono::steady_clock::now();
      const auto control_period = std::chrono::duration_cast<std::chrono::microseconds>(
          std::chrono::duration<double>(S.control_dt));
      while (true) {
        take_commands(false);
        bool closed = true;
        for (const auto& [id, v] : vehicles) closed &= v.commanded;
        if (closed || stop_requested()) break;
        if (std::chrono::steady_clock::now() - t_close > std::chrono::duration<double>(S.match_timeout))
          throw StartupIncomplete("start-up: no actuator command for step 0 after " +
                                   std::to_string(S.match_timeout) + " s");
        for (auto& [id, v] : vehicles) publish(id, v);
        node.flush_sets();
        node.wakeup().wait_for(control_period);
      }
      spdlog::info("loop closed after {:.3f} s; clock started",
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - t_close).count());
      next = std::chrono::steady_clock::now();
      node.set_running(true);
      for (long k = 1; k <= S.last_step && !stop_requested(); ++k) {
        for (long i = 0; i < substeps; ++i) {
          next += period;
          // Wait for the physics tick, taking commands the moment they arrive (their latency
          // is measured on arrival); they act from this tick on (zero-order hold).
          while (true) {
            take_commands(false);
            const auto now = std::chrono::steady_clock::now();
            if (now >= next) {
              if (now - next > period) ++overruns;
              worst = std::max(worst, now - next);
              break;
            }
            node.wakeup().wait_for(std::chrono::duration_cast<std::chrono::microseconds>(next - now));
          }
          const auto now = std::chrono::steady_clock::now();
          for (auto& [id, v] : vehicles) {
            if (!v.commanded) continue;
            const double age = std::chrono::duration<double>(now - v.last_command).count();
            const FailsafePhase p = failsafe_phase(fs, age);
            if (p != v.failsafe) {
              if (v.failsafe == FailsafePhase::Off) {
                ++v.failsafe_entries;
                v.failsafe_since = now;
                spdlog::warn("vehicle {}: failsafe: {} (no fresh actuator command for {:.3f} s)",
                             id, to_string(p), age);
              } else if (p == FailsafePhase::Off) {
                spdlog::warn("vehicle {}: failsafe left after {:.3f} s: fresh commands again", id,
                             std::chrono::duration<double>(now - v.failsafe_since).count());
              } else {
                spdlog::warn("vehicle {}: failsafe: {}", id, to_string(p));
              }
              v.failsafe = p;
              quad_msgs::PlantStatus st;
              st.vehicle_id(id);
              st.send_time_ns(now_ns());
              st.failsafe(static_cast<unsigned>(p));
              st.failsafe_entries(v.failsafe_entries);
              st.command_age_s(age);
              plant_status.write(st);
            }
            integrate(id, v, p == FailsafePhase::Off ? v.u : failsafe_command(fs, v.body.params(), v.x, p), h, crashed);
          }
        }
        for (auto& [id, v] : vehicles) {
          v.k = k;
          publish(id, v);
        }
        node.flush_sets();
        node.report_links();
      }
      finished = !stop_requested();
      if (overruns > 0)
        spdlog::warn("{} physics step(s) started more than a step late (the latest by {:.1f} ms)",
                     overruns, std::chrono::duration<double, std::milli>(worst).count());
    }
    node.set_running(false);
    // The loop's own time: from matched to the last step (not the wait for the others below).
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t_run).count();
    const std::string status = node.status_report();  // before the others stop
    truth_feed.finish(finished);
    if (!lockstep) {
      // In lock-step every sample was answered before the loop ended.
      measurement.wait_for_acks(std::chrono::milliseconds(500));
      node.report_links(true);  // the final counts
    }
    if (deferred > 0) spdlog::info("vehicles waited {} time(s) for the recorder", deferred);
    long steps = S.last_step;  // steps integrated (by the slowest vehicle)
    std::uint64_t digest = 1469598103934665603ULL;  // of the vehicles' digests, in id order
    for (const auto& [id, v] : vehicles) {
      steps = std::min(steps, v.k);
      for (int i = 0; i < 8; ++i) digest = (digest ^ ((v.digest >> (8 * i)) & 0xff)) * 1099511628211ULL;
    }
    long failsafes = 0;
    for (const auto& [id, v] : vehicles) failsafes += v.failsafe_entries;
    spdlog::info("state digest {:016x} (FNV-1a of every state published); rejected_commands={} "
                 "failsafe_entries={} crashed_vehicles={}", digest, rejected, failsafes, crashed);
    spdlog::info("{} {} steps in {:.3f} s ({:.0f} steps/s); loop latency {}; status: {}",
                 finished ? "finished" : "stopped", steps, wall,
                 static_cast<double>(steps) / wall, latency_report(latency_us), status);
    return 0;
  });
}
