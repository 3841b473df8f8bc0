// The end of a launched run: a killed recorder's CSVs cut back to whole lines, what the run
// says, the figures (quad_figures), and the verdict (verdict.h).
#pragma once

#include <vector>

#include "children.h"
#include "launch_options.h"
#include "supervise.h"
#include "verdict.h"

namespace quad::launch {

Verdict finish_run(const SuperviseResult& run, const std::vector<Child>& children,
                   const LaunchOptions& o, const LaunchConfig& c);

}  // namespace quad::launch
