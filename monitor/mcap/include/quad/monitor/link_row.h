// A link report as the recording keeps it: one row of links.csv (links_csv.h) per link of a
// LinkReport sample (idl/Quad.idl), for the recorder and the MCAP playback.
#pragma once

#include "Quad.h"
#include "quad/monitor/links_csv.h"

namespace quad::dds {

// One row of links.csv: link `e` of report `r`, which came when the run's newest step was at
// `t` [s] (its refused samples summed over the reasons).
LinkRow link_row(const quad_msgs::LinkReport& r, const quad_msgs::LinkEntry& e, double t);

}  // namespace quad::dds
