// Quaternions from and to rotation vectors (angle times unit axis): the exp and log maps.
// The trainer stores character channels as log maps relative to the rest rotation, so
// both directions must stay exact near the zero rotation: neither divides 0 by 0 (the
// axis is carried by the vector part itself, never by a separately normalised axis).
#pragma once

#include <stdint.h>

#include "fixed/types.h"

namespace puppet::rt {

// (cos(angle/2), sin(angle/2) * axis) for a unit axis (q30, as normalize gives) and any
// angle_q28_t. The half angle is exact (Q29 is the same integer), so only the sine,
// cosine and products round: within 1 LSB.
QuatQ30 quat_from_axis_angle(Vec3Q30 unit_axis, angle_q28_t angle);

// The exp map: the rotation by |r| about r / |r|, for any components (|r| may exceed a
// turn). r = 0 gives the identity exactly; below |r| = 2^14 LSB the result is exactly
// (1, r/2), i.e. (2^30, 2r) as integers. Within 3 LSB (|r| is rounded to Q28).
QuatQ30 quat_from_rotvec(RotVecQ28 r);

// The log map: angle * axis with the angle in [0, pi] (q and -q give the same vector).
// q need not be unit: only its direction matters. The identity (and the zero
// quaternion) give 0. Within 1.02 LSB.
RotVecQ28 quat_to_rotvec(QuatQ30 q);

// angle * c / |c| in angle_q28_t, for the angle in Q64 turns (at most half a turn) and s,
// the rounded |c| (s = 0 gives 0). Shared by the log map and the swing (swing.h).
RotVecQ28 scale_axis_by_angle(const int32_t c[3], uint32_t s, uint64_t angle_turns);

}  // namespace puppet::rt
