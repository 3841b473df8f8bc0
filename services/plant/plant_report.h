// The plant process's last word: its final log lines and its status file (status.h): the
// digest, steps and speed, the loop latencies, crashes, the failsafe, and per vehicle its
// failsafe history, saturation and final state.
#pragma once

#include <string>

#include "plant_loop.h"

namespace quad::dds {

void report(const roles::PlantService& plant, const Node& node, const ServiceOptions& opt,
            bool finished, bool lockstep, double wall, const std::string& status,
            const RealtimeRun& rt, const std::string& stall);

}  // namespace quad::dds
