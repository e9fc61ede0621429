// FeatureJob's first half (the trainer's BodyNormaliser): which joints count, whether the
// frame is taken, and the body's estimates (size, heading, bone directions) updated from it.
// Private to the job; features_job.h documents the formats.
#pragma once

#include <stdint.h>

#include "fixed/types.h"
#include "jobs/features_job.h"

namespace puppet::rt {

// One frame as the body reads it. Lengths and vectors are taken in half millimetres (every
// position doubled), so the midpoints of the hips and of the shoulders are whole numbers.
struct BodyFrame {
  Vec3Mm position[kFeatureJoints];  // mm, |component| < 2^14; 0 for an untracked joint
  bool tracked[kFeatureJoints];     // inferred or tracked, and within kFeatureMaxCoordinateMm
};

BodyFrame read_body_frame(const Vec3Mm* positions, const uint8_t* tracking);

// HipLeft + HipRight: the root, doubled.
Vec3Mm frame_root2(const BodyFrame& frame);

// The mean length of the ten size bones in mm * 2^16, or 0 when an end of one is not
// tracked (trainer: frame_body_size_mm).
uint32_t frame_body_size_q16(const BodyFrame& frame);

// Whether the frame is taken (the torso seen; the root within the jump limit of the last
// one; a new body's size bones all seen).
bool body_accepts(const FeatureParams& params, const FeatureState& state, const BodyFrame& frame);

// The estimates of an accepted frame, in the reference's order: size, heading, root, pose.
// `state.has_body` is still that of the previous frame (0 for a new body).
void update_body(const FeatureParams& params, const BodyFrame& frame, FeatureState& state);

// The body frame's (x, z) of a camera-space vector (x, z), |x|, |z| < 2^31, in its units
// times 2^14: one rounding each of hx x + hz z and -hz x + hx z.
void turn_to_body_q14(const FeatureState& state, int32_t x, int32_t z, int64_t* out_x,
                      int64_t* out_z);

// round(num / den), halves away from zero, for |num| < 2^63 and den > 0 (saturated to
// int64's range of a uint32 quotient, as divide_rounded).
int64_t rounded_quotient(int64_t num, uint32_t den);

}  // namespace puppet::rt
