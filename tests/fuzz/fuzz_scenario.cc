// Scenario files (quad/scenario/scenario_loader.h): any text gives one ScenarioError or a
// Scenario that can be flown: a positive, bounded step count, finite steps and duration, at
// least one vehicle. Anything else (a yaml-cpp exception, a crash, a negative count) is a bug.
#include <cmath>
#include <cstdlib>
#include <string>

#include "quad/scenario/scenario_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  quad::Scenario s;
  try {
    s = quad::parse_scenario(text, "fuzz.yaml");
  } catch (const quad::ScenarioError&) {
    return 0;
  }
  const bool flyable = std::isfinite(s.dt) && s.dt > 0 && std::isfinite(s.duration) &&
                       s.duration >= s.dt && s.steps() >= 1 && s.steps() <= 100'000'000 &&
                       s.control_steps(quad::Mode::Realtime) >= 1 && !s.vehicles.empty() &&
                       std::isfinite(s.converge_within) && s.converge_within > 0;
  if (!flyable) std::abort();  // accepted, but not a flight: the loader let nonsense through
  return 0;
}
