// The scenario's `faults:` list (the loader's internals).
#pragma once

#include <set>
#include <vector>

#include "field.h"
#include "quad/faults/link_fault.h"

namespace quad::scenario_detail {

// `list`: a list of {topic, reader?, vehicle?, delay?, jitter?, jitter_distribution?, loss?,
// burst?: {enter, exit, loss_good?, loss_bad?}}; `vehicles`: the scenario's ids.
std::vector<FaultRule> parse_faults(const Field& list, const std::set<int>& vehicles);

}  // namespace quad::scenario_detail
