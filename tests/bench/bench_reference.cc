// Compute floor of the paper scenario: one vehicle, 40 s at 1 kHz (40 001 steps), through the
// same VehicleLoop the reference runner uses, without file output; the same for the vehicle
// with every model beyond the paper on (tests/bench/every_model.yaml: rotors, wind, drag, a
// disturbance, sensors, the geometric law), whose per-step cost must stay within 2x. Also
// one step alone and the per-library costs, to show where a step's time goes.
#include <benchmark/benchmark.h>

#include "quad/loop/vehicle_loop.h"
#include "quad/scenario/scenario_loader.h"

namespace {

const quad::Scenario& paper() {
  static const quad::Scenario s =
      quad::load_scenario(QUAD_SOURCE_DIR "/deploy/scenarios/paper.yaml");
  return s;
}

const quad::Scenario& every_model() {
  static const quad::Scenario s =
      quad::load_scenario(QUAD_SOURCE_DIR "/tests/bench/every_model.yaml");
  return s;
}

void Flight40s(benchmark::State& state, const quad::Scenario& s) {
  for (auto _ : state) {
    quad::VehicleLoop loop(s.vehicles[0], s.dt);
    quad::VehicleSample last;
    for (long k = 0; k <= s.steps(); ++k) last = loop.step();
    benchmark::DoNotOptimize(last);
  }
  state.counters["steps"] = static_cast<double>(s.steps() + 1);
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(s.steps() + 1),
                                                     benchmark::Counter::kIsIterationInvariantRate);
}
void PaperScenario40s(benchmark::State& state) { Flight40s(state, paper()); }
void EveryModel40s(benchmark::State& state) { Flight40s(state, every_model()); }
BENCHMARK(PaperScenario40s)
    ->Unit(benchmark::kMillisecond)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true);
BENCHMARK(EveryModel40s)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);

void OneStep(benchmark::State& state) {
  quad::VehicleLoop loop(paper().vehicles[0], paper().dt);
  for (auto _ : state) benchmark::DoNotOptimize(loop.step());
}
BENCHMARK(OneStep)->Unit(benchmark::kNanosecond);

void PlantRk4Step(benchmark::State& state) {
  const quad::RigidBody body(paper().vehicles[0].plant);
  quad::RigidBodyState x = paper().vehicles[0].initial;
  for (auto _ : state) {
    x = body.step(x, {9.8, quad::Vec3(1e-3, 0, 0)}, 1e-3);
    benchmark::DoNotOptimize(x);
  }
}
BENCHMARK(PlantRk4Step)->Unit(benchmark::kNanosecond);

}  // namespace

BENCHMARK_MAIN();
