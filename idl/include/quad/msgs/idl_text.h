// The text of idl/Quad.idl, compiled in: the schema the MCAP recordings carry for their
// messages (schema encoding "omgidl", the type named, e.g., "quad_msgs::Truth").
#pragma once

#include <string>

namespace quad_msgs {

const std::string& idl_text();

}  // namespace quad_msgs
