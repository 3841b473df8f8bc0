// The plant process's wiring: its node, endpoints and PlantService (quad/roles/plant_service.h),
// the start-up handshake, the loop (plant_loop.h) and the report (plant_report.h).
#pragma once

#include "quad/runtime/service.h"

namespace quad::dds {

// Serves the scenario's vehicles of `opt` to the end of the run, or until stopped;
// `expect_ready`: the processes to wait for on process_ready before step 0. The exit code,
// declared (declare_exit). Throws ConfigError, ScenarioError or DdsError.
int run_plant(const ServiceOptions& opt, int expect_ready);

}  // namespace quad::dds
