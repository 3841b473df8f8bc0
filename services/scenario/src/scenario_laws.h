// A vehicle's choice of control laws (the loader's internals; quad/attitude_controller/
// attitude_law.h).
#pragma once

#include "field.h"
#include "quad/loop/scenario.h"

namespace quad::scenario_detail {

// `attitude_law`: a law's name, or {type: name, <its parameters>}, each a number, a list of
// numbers or 3 rows of 3. Checked by building the law with the vehicle's gains (which the
// adaptive law reads): an unknown name, key or bad value fails at its key.
AttitudeLawChoice parse_attitude_law(const Field& f, const VehicleConfig& v);

}  // namespace quad::scenario_detail
