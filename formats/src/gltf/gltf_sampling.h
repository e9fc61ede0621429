// Evaluating one animation sampler at a time, as the glTF spec defines it: LINEAR (slerp for
// rotations), STEP, and CUBICSPLINE (cubic Hermite with the stored in/out tangents, the
// result normalized for rotations). Before the first key the first value holds, after the
// last key the last value.
#pragma once

#include <vector>

#include "model/geometry.h"

namespace puppet::formats::gltf_detail {

enum class Interpolation { Linear, Step, CubicSpline };

template <typename T>
struct Track {
  Interpolation mode = Interpolation::Linear;
  std::vector<double> times;  // strictly increasing
  // One value per key; for CUBICSPLINE three per key: in-tangent, value, out-tangent.
  std::vector<T> values;
};

Vec3 sample(const Track<Vec3>& track, double t);
Quat sample(const Track<Quat>& track, double t);

}  // namespace puppet::formats::gltf_detail
