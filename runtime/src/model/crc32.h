// The model's payload checksum is the container's (container/crc32.h); this name stays for
// the code that reseals or checks model bytes by it (the trainer's export check, the tests).
#pragma once

#include "container/crc32.h"

namespace puppet::rt::model {

using container::crc32;

}  // namespace puppet::rt::model
