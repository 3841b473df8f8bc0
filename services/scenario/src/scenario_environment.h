// The scenario's wind and disturbances (the loader's internals; quad/plant/environment.h).
#pragma once

#include <vector>

#include "field.h"
#include "quad/plant/environment.h"

namespace quad::scenario_detail {

// `wind`: {mean?, turbulence?: {intensity, length_scale?, airspeed?}, gusts?: [{start, duration,
// amplitude}]}.
WindParams parse_wind(const Field& wind);

// `list`: [{force | torque: [x, y, z], shape?: constant | step | sine, at?, frequency?, phase?}].
std::vector<Disturbance> parse_disturbances(const Field& list);

}  // namespace quad::scenario_detail
