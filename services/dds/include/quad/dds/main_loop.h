// The main loop of a service: wait for data (or a 50 ms tick), let the service drain its
// readers, stop when it says it is done or on SIGINT/SIGTERM.
#pragma once

#include <chrono>
#include <functional>

#include "quad/dds/node.h"
#include "quad/dds/service.h"

namespace quad::dds {

// Calls step() after each wakeup until it returns true (done) or a stop signal arrives;
// returns true when done, false when stopped.
inline bool run_until_done(Node& node, const std::function<bool()>& step) {
  while (!stop_requested()) {
    if (step()) return true;
    node.wakeup().wait_for(std::chrono::milliseconds(50));
  }
  return false;
}

}  // namespace quad::dds
