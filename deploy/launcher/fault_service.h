// The launcher's fault table (docs/operations.md, "Faults on the links"): the faults in force for
// the run, from the scenario's `faults:` at start, changed by quadctl's commands (fault_command),
// published on `faults` (RELIABLE, TRANSIENT_LOCAL: the launcher lives as long as the run, so every
// process that joins or restarts gets the table in force). Each change is validated (a lock-step
// run refuses loss) and logged; a refused command is answered in the table's last_error.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "Quad.h"
#include "quad/dds/node.h"
#include "quad/faults/link_fault.h"
#include "quad/loop/scenario.h"

namespace quad {

class FaultService {
 public:
  // Throws dds::ConfigError when the scenario's faults do not fit the mode.
  FaultService(dds::Node& node, const Scenario& s, Mode mode);
  // Handles the commands that arrived; call from the launcher's loop.
  void poll();

 private:
  void publish();
  std::string apply(const quad_msgs::FaultCommand& c);  // "" done, else why refused
  bool lockstep_;
  std::set<int> vehicles_;
  quad_msgs::FaultTable table_;
  std::vector<FaultRule> rules_;
  dds::Writer<quad_msgs::FaultTable> out_;
  dds::Reader<quad_msgs::FaultCommand> in_;
};

}  // namespace quad
