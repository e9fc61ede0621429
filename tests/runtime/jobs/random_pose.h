// Random unit quaternions and rotation vectors for the pose jobs' tests.
#pragma once

#include <random>

#include "double_quat.h"

namespace puppet::test {

inline DQuat random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> normal;
  return normalized({normal(rng), normal(rng), normal(rng), normal(rng)});
}

// A rotation of a random axis and an angle up to max_angle (radians).
inline DQuat random_turn(std::mt19937_64& rng, double max_angle, double rotvec[3] = nullptr) {
  std::normal_distribution<double> normal;
  double axis[3] = {normal(rng), normal(rng), normal(rng)};
  const double length = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  const double angle = std::uniform_real_distribution<double>(0, max_angle)(rng);
  double v[3];
  for (int i = 0; i < 3; ++i) v[i] = axis[i] / length * angle;
  if (rotvec != nullptr) {
    for (int i = 0; i < 3; ++i) rotvec[i] = v[i];
  }
  return exp_rotvec(v[0], v[1], v[2]);
}

}  // namespace puppet::test
