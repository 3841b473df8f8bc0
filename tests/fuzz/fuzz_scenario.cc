// Scenario files (quad/scenario/scenario_loader.h): any text gives a Scenario or one ScenarioError;
// anything else escaping (a yaml-cpp exception, a crash) is a bug.
#include <string>

#include "quad/scenario/scenario_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    quad::parse_scenario(text, "fuzz.yaml");
  } catch (const quad::ScenarioError&) {
  }
  return 0;
}
