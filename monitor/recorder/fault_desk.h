// The dashboard's fault panel on the run's fault table. A change from the page goes the way
// quadctl's goes (deploy/quadctl/fault_command.h): a FaultCommand to the launcher on
// fault_command, answered by the table the launcher publishes on `faults` with this desk's name
// and the command's number; so the launcher checks it against the run, and the event log, the
// MCAP and links.csv record it as they record quadctl's. Thread-safe: submit() runs on the
// dashboard's threads, on_table() on the recorder's loop (ControlFeeds).
#pragma once

#include <condition_variable>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <string>

#include "Quad.h"
#include "quad/dds/node.h"
#include "quad/loop/scenario.h"
#include "quad/monitor/dashboard_server.h"

namespace quad {

class FaultDesk {
 public:
  // `from`: this desk's name in the commands (unique on the domain: monitor_id()).
  FaultDesk(dds::Node& node, Mode mode, std::string from, double answer_timeout_s = 5.0);

  // A command from the page: op "set" or "clear", `body` the request's JSON
  // (quad/runtime/fault_request.h). 200 with the new table; 400 for a request that is not a fault
  // or one the launcher refused, with {"error"}; 503 when no launcher is there to hold the
  // faults; 504 when it did not answer in time.
  DashboardServer::Answer submit(const std::string& op, const std::string& body);
  // A table on `faults` (every one, from the recorder's loop).
  void on_table(const quad_msgs::FaultTable& t);
  // The table in force as JSON (fault_table_json), "" before the first.
  std::string table_json() const;

 private:
  mutable std::mutex mutex_;
  std::condition_variable answered_;
  dds::Writer<quad_msgs::FaultCommand> out_;
  std::string from_;
  double timeout_s_;
  unsigned long long next_id_ = 1;
  std::optional<quad_msgs::FaultTable> latest_;
  std::set<unsigned long long> waiting_;                         // requests waiting
  std::map<unsigned long long, quad_msgs::FaultTable> answers_;  // request -> its answer
};

}  // namespace quad
