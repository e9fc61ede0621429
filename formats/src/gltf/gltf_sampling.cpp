#include "gltf/gltf_sampling.h"

#include <algorithm>

namespace puppet::formats::gltf_detail {

namespace {

Quat operator*(const Quat& q, double s) {
  return {q.w * s, q.x * s, q.y * s, q.z * s};
}
Quat operator+(const Quat& a, const Quat& b) {
  return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
}

Vec3 interpolate(const Vec3& a, const Vec3& b, double u) {
  return a + (b - a) * u;
}
Quat interpolate(const Quat& a, const Quat& b, double u) {
  return slerp(a, b, u);
}
Vec3 finish(const Vec3& v) {
  return v;
}
Quat finish(const Quat& q) {
  return normalized(q);
}

template <typename T>
T sample_track(const Track<T>& track, double t) {
  const std::vector<double>& times = track.times;
  const bool cubic = track.mode == Interpolation::CubicSpline;
  auto value = [&](std::size_t key) { return track.values[cubic ? 3 * key + 1 : key]; };
  const std::size_t last = times.size() - 1;
  if (t <= times.front()) return finish(value(0));
  if (t >= times[last]) return finish(value(last));
  // times[k] <= t < times[k + 1]
  std::size_t k =
      static_cast<std::size_t>(std::upper_bound(times.begin(), times.end(), t) - times.begin()) - 1;
  const double dt = times[k + 1] - times[k];
  const double u = (t - times[k]) / dt;
  switch (track.mode) {
    case Interpolation::Step:
      return finish(value(k));
    case Interpolation::Linear:
      return finish(interpolate(value(k), value(k + 1), u));
    case Interpolation::CubicSpline: {
      const double u2 = u * u, u3 = u2 * u;
      const T& p0 = track.values[3 * k + 1];
      const T& m0 = track.values[3 * k + 2];  // out-tangent of key k
      const T& p1 = track.values[3 * (k + 1) + 1];
      const T& m1 = track.values[3 * (k + 1)];  // in-tangent of key k + 1
      return finish(p0 * (2 * u3 - 3 * u2 + 1) + m0 * (dt * (u3 - 2 * u2 + u)) +
                    p1 * (-2 * u3 + 3 * u2) + m1 * (dt * (u3 - u2)));
    }
  }
  return finish(value(k));
}

}  // namespace

Vec3 sample(const Track<Vec3>& track, double t) {
  return sample_track(track, t);
}
Quat sample(const Track<Quat>& track, double t) {
  return sample_track(track, t);
}

}  // namespace puppet::formats::gltf_detail
