// Random inputs for the fixed-point tests: integers of every magnitude (a uniform int32 is
// almost always huge, so the width is drawn first), and unit vectors and quaternions
// rounded to q30 from uniformly distributed directions.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include "fixed/types.h"

namespace puppet::test {

class RandomInputs {
 public:
  explicit RandomInputs(uint64_t seed) : rng_(seed) {}

  // Any int32: a random width from 0 to 31 bits, then a random value of that width and
  // sign; one draw in 16 is an edge (0, +-1, the extremes).
  int32_t any_int32() {
    static constexpr int32_t kEdges[] = {
        0, 1, -1, INT32_MAX, INT32_MIN, INT32_MIN + 1, 1 << 30, -(1 << 30)};
    if (rng_() % 16 == 0) return kEdges[rng_() % 8];
    const int64_t full = static_cast<int64_t>(rng_() >> 32) - (int64_t{1} << 31);
    return static_cast<int32_t>(full / (int64_t{1} << (rng_() % 32)));
  }

  // An integer of exactly `bits` bits of magnitude (bits in [1, 31]), random sign.
  int32_t int_of_width(int bits) {
    const uint32_t top = uint32_t{1} << (bits - 1);
    const uint32_t m = top | (static_cast<uint32_t>(rng_()) & (top - 1));
    return (rng_() & 1) ? static_cast<int32_t>(m) : -static_cast<int32_t>(m);
  }

  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  double gaussian() { return normal_(rng_); }
  uint64_t bits() { return rng_(); }

  // A uniformly distributed direction, rounded to q30 (so within 0.5 LSB per component
  // of unit length, not exactly unit).
  rt::Vec3Q30 unit_vec3() {
    double v[3];
    normal_direction(v, 3);
    return {to_q30(v[0]), to_q30(v[1]), to_q30(v[2])};
  }

  rt::QuatQ30 unit_quat() {
    double v[4];
    normal_direction(v, 4);
    return {to_q30(v[0]), to_q30(v[1]), to_q30(v[2]), to_q30(v[3])};
  }

  static int32_t to_q30(double v) { return static_cast<int32_t>(std::lround(v * (1 << 30))); }

 private:
  void normal_direction(double* v, int n) {
    double length = 0;
    do {
      length = 0;
      for (int i = 0; i < n; ++i) {
        v[i] = normal_(rng_);
        length += v[i] * v[i];
      }
    } while (length < 1e-6);
    length = std::sqrt(length);
    for (int i = 0; i < n; ++i) v[i] /= length;
  }

  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace puppet::test
