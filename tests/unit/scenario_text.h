// Scenario texts for the loader's tests: a paper vehicle as vehicle_defaults, and the one error
// a text gets.
#pragma once

#include <string>

#include "quad/scenario/scenario_loader.h"

namespace quad::testing {

// "vehicle_defaults:" with the paper's vehicle, gains and trajectory (7 lines).
inline constexpr const char* kPaperVehicleDefaults =
    "vehicle_defaults:\n"
    "  mass: 1.0\n"
    "  inertia: [0.01, 0.05, 0.05]\n"
    "  initial: {position: [0, 0, 0], attitude: [1, 0, 0, 0]}\n"
    "  gains: {K1: [4, 3, 15], K2: [5, 3.5, 8], L1: [10, 15, 16], L2: [16, 36, 60],\n"
    "          K_xi: [3, 3, 3], k_eps: 2, Gamma: [0.02, 0.02, 0.01], lambda: 5}\n"
    "  trajectory: {type: paper}\n";

// The loader's message for `text` read as `origin` ("" when it loads).
inline std::string scenario_error(const std::string& text, const std::string& origin) {
  try {
    parse_scenario(text, origin);
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

}  // namespace quad::testing
