// Deployment files (quad/scenario/deployment.h): any text gives a Deployment or one
// DeploymentError; anything else escaping is a bug.
#include <string>

#include "quad/scenario/deployment.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const quad::launch::Deployment d = quad::launch::parse_deployment(text, "/fuzz/deploy.yaml");
    quad::launch::check_vehicles(d, {0, 1, 2, 3});
  } catch (const quad::launch::DeploymentError&) {
  }
  return 0;
}
