// The main loop of a service: the service's step (drain the readers, act) runs as the node's
// handler, on the DDS thread that delivers data, and every 50 ms from here (what it wrote
// goes out when it returns: sample sets); the loop ends when
// the step says the process is done, or on SIGINT/SIGTERM. It also sends the process's link
// reports (Node::report_links).
#pragma once

#include <chrono>
#include <functional>

#include "quad/dds/node.h"
#include "quad/runtime/service.h"

namespace quad::dds {

// Calls step() after each wakeup until it returns true (done) or a stop signal arrives;
// returns true when done, false when stopped.
inline bool run_until_done(Node& node, const std::function<bool()>& step,
                           std::chrono::microseconds tick = std::chrono::milliseconds(50)) {
  // What the step wrote goes out as sample sets once it is over (sample_set.h).
  node.dispatcher().set([&node, &step] {
    const bool done = step();
    node.flush_sets();
    return done;
  });
  node.start_link_reports();
  bool done = false;
  while (!stop_requested()) {
    node.faults().clear_due();  // the readers note again what they hold (fault_gate.h)
    if ((done = node.dispatcher().run(true))) break;
    node.report_links();
    node.wakeup().wait_for(node.faults().wait(tick));
  }
  node.report_links(true);  // the final counts
  node.dispatcher().clear();
  if (auto e = node.dispatcher().error()) std::rethrow_exception(e);
  return done;
}

}  // namespace quad::dds
