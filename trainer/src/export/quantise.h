// The export's rounding of doubles into the model's integer formats (models/FORMAT.md,
// "Notation"). Each refuses, with std::invalid_argument naming `what`, a value the format
// cannot hold, so a model never stores a silently wrapped number.
#pragma once

#include <cstdint>
#include <string>

#include "fixed/types.h"
#include "jobs/clip_sample_job.h"
#include "model/geometry.h"

namespace puppet::trainer {

// round(x * 2^frac_bits) as int32 (halves away from zero); throws when it does not fit.
std::int32_t to_fixed(double x, int frac_bits, const std::string& what);

// A rotation as a unit quaternion in q30 (normalised first; w >= 0 is not imposed).
rt::QuatQ30 to_quat_q30(const formats::Quat& q);
// A clip key: normalised, w >= 0, each component round(c * 32768) clamped to +-32767.
rt::ClipKeyRecord to_clip_key(const formats::Quat& q);
// A unit vector in q30.
rt::Vec3Q30 to_vec_q30(double x, double y, double z);
// Millimetres rounded to whole mm.
rt::Vec3Mm to_mm(const formats::Vec3& v, const std::string& what);

}  // namespace puppet::trainer
