// Which names can stand as one part of an OSC 1.0 address. puppet-run sends each joint as
// /puppet/joint/<name> (docs/drivers/kinect.md, "OSC stream"); OSC 1.0 allows in an address
// part printable ASCII only, and none of ' ' # * , / ? [ ] { } (a '/' splits the part, the
// others are pattern characters a receiver would match rather than read). The trainer refuses
// such a joint name at fit time, puppet-run refuses a model with one before it streams.
#pragma once

#include <string>
#include <string_view>

#include "model/skeleton.h"

namespace puppet::formats {

// "" when `name` is a valid OSC address part, else why not, naming the first offending byte:
// "is empty", "has a space at byte 4", "has '/' at byte 3", "has a non-ASCII byte 0xc3 at
// byte 6", "has the control byte 0x09 at byte 2".
std::string osc_name_problem(std::string_view name);

// Throws std::invalid_argument "joint N 'NAME' cannot be an OSC address part
// (/puppet/joint/NAME): it PROBLEM; rename it ..." for the first joint whose name is not.
void require_osc_joint_names(const Skeleton& skeleton);

}  // namespace puppet::formats
