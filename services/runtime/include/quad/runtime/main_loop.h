// The main loop of a service: the service's step (drain the readers, act) runs as the node's
// handler, on the DDS thread that delivers data, and every 50 ms from here (what it wrote
// goes out when it returns: sample sets); the loop ends when
// the step says the process is done, or on SIGINT/SIGTERM. It also sends the process's link
// reports (Node::report_links).
#pragma once

#include <spdlog/spdlog.h>

#include <chrono>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "quad/dds/node.h"
#include "quad/runtime/service.h"
#include "quad/runtime/status.h"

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

// A role process's loop: the outputs' resend to late readers and `take()` (its inputs to the
// service) after each wakeup, until the service is done or the process is stopped; deadline
// misses count from step 1 (the loop is closed) until the service is done.
template <class Service, class Writer, class Take>
bool serve(Node& node, const Service& service, Writer& output, Take&& take) {
  return run_until_done(node, [&] {
    output.resend_to_new_readers();  // a reader that matched late gets the latest
    take();
    node.set_running(service.stepping() && !service.done());
    return service.done();
  });
}

// The end every controller process shares: its record feed closed (whole when finished), its
// output acknowledged (2 s at most), the final log line (with `counters`, e.g.
// "stale_inputs_skipped=0; ") and the status file's common part, with vehicles_done, for the
// role to add to before write_status.
template <class Service, class Feed, class Writer>
nlohmann::json finish_role(Node& node, const Service& service, Feed& feed, Writer& output,
                           bool finished, const std::string& role, const ServiceOptions& opt,
                           const std::string& counters = "") {
  feed.finish(finished);
  output.wait_for_acks(std::chrono::milliseconds(2000));
  spdlog::info("{} ({} vehicle(s) done); {}status: {}", finished ? "finished" : "stopped",
               service.vehicles_done(), counters, node.status_report());
  nlohmann::json st = status_of(node, role, opt.name_or(role.c_str()), finished);
  st["vehicles_done"] = service.vehicles_done();
  return st;
}

}  // namespace quad::dds
