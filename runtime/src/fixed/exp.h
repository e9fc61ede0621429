// The exponential for the RBF kernel exp(-gamma * |u - v|^2).
#pragma once

#include "fixed/types.h"

namespace puppet::rt {

// exp(-x) in q30 for x in Q16.16. Any int32: x <= 0 gives 1.0 (2^30) exactly, and every x
// above 31 ln 2 = 21.49 (where exp(-x) * 2^30 drops below 1/2) gives exactly 0. Within
// 0.5 + 2e-4 LSB of the true value (docs/runtime/fixed-point.md has the measured figure).
q30_t exp_neg_q16_16(q16_16_t x);

}  // namespace puppet::rt
