// The tracker file's container: PUPPETTK, its own version (tracker_format.h), its section ids
// with their names and record sizes, for the container code that opens and writes it.
#pragma once

#include "container/container_format.h"

namespace puppet::rt::tracker {

const container::ContainerFormat& tracker_container();

}  // namespace puppet::rt::tracker
