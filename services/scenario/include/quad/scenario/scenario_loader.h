// Loading a scenario YAML file (deploy/scenarios/*.yaml) into quad::Scenario, validated once:
// known keys only, finite numbers, positive mass and inertia, symmetric positive-definite gains,
// dt > 0, a unit attitude quaternion, unique vehicle ids. A bad file raises one ScenarioError
// whose message names the file, the line, the key and the reason, e.g.
//   paper.yaml:14: vehicles[0].gains.K1: must be symmetric positive definite (finite)
// The file format is documented in deploy/scenarios/README.md.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include "quad/loop/scenario.h"

namespace quad {

class ScenarioError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

Scenario load_scenario(const std::filesystem::path& path);

// The same from text; `origin` names the source in messages.
Scenario parse_scenario(const std::string& text, const std::string& origin);

}  // namespace quad
