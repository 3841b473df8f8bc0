// The coordinating launcher's own participant: it publishes every vehicle's mission (RELIABLE,
// TRANSIENT_LOCAL: whoever joins gets it) and holds the faults in force (fault_service.h).
// One launcher of a run coordinates: the only one without a deployment file, the file's
// coordinator host with one.
#pragma once

#include <optional>

#include "fault_service.h"
#include "launch_options.h"
#include "quad/dds/node.h"

namespace quad::launch {

class Coordinator {
 public:
  Coordinator(const LaunchOptions& o, const LaunchConfig& c);
  // quadctl's fault commands that arrived (call from the supervision loop).
  void poll() { faults_->poll(); }
  // Other processes of this run id on the domain, heard by the launcher's participant
  // (Participant::same_run_participants).
  std::vector<std::string> same_run() const { return node_.participant().same_run_participants(); }

 private:
  dds::Node node_;
  std::optional<FaultService> faults_;
};

}  // namespace quad::launch
