// The runtime's number formats. Every quantity carries its format in its type name, as
// CMSIS-DSP does: q30_t is an int32 whose value is raw / 2^30. docs/runtime/fixed-point.md
// says why each format was chosen (the worst-case ranges of the products).
#pragma once

#include <stdint.h>

namespace puppet::rt {

// Unit-vector and quaternion components: 1.0 = 2^30, range [-2, 2), so the sum of two
// unit components (1 + dot, a + b in nlerp) still fits.
using q30_t = int32_t;
// Stored weights in [-1, 1): 1.0 would be 2^15 (not representable; 32767 is 1 - 2^-15).
using q15_t = int16_t;
// General scalars: 1.0 = 2^16, range [-32768, 32768).
using q16_16_t = int32_t;
// Angles in radians: 1 rad = 2^28, range [-8, 8) rad, enough for the sum of two angles
// in (-pi, pi]. Resolution 3.7e-9 rad.
using angle_q28_t = int32_t;
// Positions and lengths in millimetres.
using mm_t = int32_t;

constexpr q30_t kQ30One = 1 << 30;
constexpr q16_16_t kQ16One = 1 << 16;
// round(pi * 2^28): the half turn in angle_q28_t (it lies 0.47 LSB above pi).
constexpr angle_q28_t kPiQ28 = 843314857;

struct Vec3Mm {
  mm_t x, y, z;
};

struct Vec3Q30 {
  q30_t x, y, z;
};

// Hamilton quaternion (w, x, y, z), active; a * b applies b first.
struct QuatQ30 {
  q30_t w, x, y, z;
};

// A rotation vector: angle (radians) times unit axis, each component in angle_q28_t.
// Character channels and user swing channels are stored this way.
struct RotVecQ28 {
  angle_q28_t x, y, z;
};

// Row-major rotation matrix, entries in q30.
struct Mat3Q30 {
  q30_t m[3][3];
};

constexpr QuatQ30 kQuatIdentity = {kQ30One, 0, 0, 0};

}  // namespace puppet::rt
