// Scaling of an int32 vector (3-vector or quaternion) to unit length in q30, shared by
// vectors and quaternions.
#pragma once

#include <stdint.h>

#include "fixed/types.h"

namespace puppet::rt {

// out = in / |in| in q30 for n = 3 or 4 components of any scale (only the direction
// matters). Returns false, and writes nothing, for the zero vector. Each component is
// within 1 LSB of the true unit vector (0.5 from the final rounding, 0.5 from the rounded
// length); docs/runtime/fixed-point.md has the measured figure.
bool normalize_components(const int32_t* in, int n, q30_t* out);

}  // namespace puppet::rt
