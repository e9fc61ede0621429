// quat_to_matrix and rotate: the matrix against the double matrix of the same quaternion
// (normalised in double), and rotated vectors (mm and q30) against the double rotation.
#include <catch2/catch.hpp>

#include <cmath>

#include "error_stats.h"
#include "exact.h"
#include "fixed/quat.h"
#include "fixed/rotate.h"
#include "random_inputs.h"
#include "trials.h"

using namespace puppet::rt;
using namespace puppet::test;

namespace {

// The rotation matrix of q / |q| in double.
void reference_matrix(QuatQ30 q, long double m[3][3]) {
  const long double w0 = q.w, x0 = q.x, y0 = q.y, z0 = q.z;
  const long double n = std::sqrt(w0 * w0 + x0 * x0 + y0 * y0 + z0 * z0);
  const long double w = w0 / n, x = x0 / n, y = y0 / n, z = z0 / n;
  m[0][0] = 1 - 2 * (y * y + z * z), m[0][1] = 2 * (x * y - w * z), m[0][2] = 2 * (x * z + w * y);
  m[1][0] = 2 * (x * y + w * z), m[1][1] = 1 - 2 * (x * x + z * z), m[1][2] = 2 * (y * z - w * x);
  m[2][0] = 2 * (x * z - w * y), m[2][1] = 2 * (y * z + w * x), m[2][2] = 1 - 2 * (x * x + y * y);
}

}  // namespace

TEST_CASE("quat_to_matrix rounds each entry's exact expression once, for any q") {
  RandomInputs in(80);
  for (int i = 0; i < puppet::test::random_trials(500000); ++i) {
    const QuatQ30 q = {in.any_int32(), in.any_int32(), in.any_int32(), in.any_int32()};
    const Mat3Q30 m = quat_to_matrix(q);
    const int128 w = q.w, x = q.x, y = q.y, z = q.z, one = int128{1} << 59;
    // 1 - 2 (a^2 + b^2) and 2 (a b +- c d) in q30 are (2^59 - a^2 - b^2) / 2^29 and
    // (a b +- c d) / 2^29.
    const int128 exact[3][3] = {{one - y * y - z * z, x * y - w * z, x * z + w * y},
                                {x * y + w * z, one - x * x - z * z, y * z - w * x},
                                {x * z - w * y, y * z + w * x, one - x * x - y * y}};
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) {
        REQUIRE(m.m[row][col] == clamp_to_int32(round_shift(exact[row][col], 29)));
      }
    }
  }
}

TEST_CASE("quat_to_matrix and rotate are within their bounds for unit quaternions") {
  RandomInputs in(81);
  WorstError matrix_error("quat_to_matrix, normalised input (LSB of q30)");
  WorstError mm_error("quat_rotate_mm, |v| <= 2^20 mm (mm)");
  WorstError mm_relative("quat_rotate_mm beyond the final rounding (|v| * 2^-30)");
  WorstError q30_error("quat_rotate_q30, unit v (LSB of q30)");
  for (int i = 0; i < puppet::test::random_trials(500000); ++i) {
    // As the runtime gets them: normalised by quat_normalize.
    const QuatQ30 q = quat_normalize(in.unit_quat()).q;
    const Mat3Q30 m = quat_to_matrix(q);
    long double r[3][3];
    reference_matrix(q, r);
    for (int row = 0; row < 3; ++row) {
      for (int col = 0; col < 3; ++col) {
        matrix_error.add(static_cast<double>(r[row][col] * kQ30One - m.m[row][col]),
                         {q.w, q.x, q.y, q.z});
      }
    }
    const int bits = 1 + static_cast<int>(in.bits() % 21);
    const Vec3Mm v = {in.int_of_width(bits), in.int_of_width(bits), in.int_of_width(bits)};
    const Vec3Mm got = quat_rotate_mm(q, v);
    const long double vin[3] = {static_cast<long double>(v.x), static_cast<long double>(v.y),
                                static_cast<long double>(v.z)};
    const long double length = std::sqrt(vin[0] * vin[0] + vin[1] * vin[1] + vin[2] * vin[2]);
    const int32_t out[3] = {got.x, got.y, got.z};
    for (int row = 0; row < 3; ++row) {
      const long double ref = r[row][0] * vin[0] + r[row][1] * vin[1] + r[row][2] * vin[2];
      const double e = static_cast<double>(ref - out[row]);
      mm_error.add(e, {v.x, v.y, v.z, q.w, q.x, q.y, q.z});
      mm_relative.add(std::max(0.0, std::fabs(e) - 0.5) / static_cast<double>(length) * kQ30One,
                      {v.x, v.y, v.z, q.w, q.x, q.y, q.z});
    }
    const Vec3Q30 u = in.unit_vec3();
    const Vec3Q30 ru = quat_rotate_q30(q, u);
    const int32_t uout[3] = {ru.x, ru.y, ru.z};
    for (int row = 0; row < 3; ++row) {
      const long double ref = r[row][0] * u.x + r[row][1] * u.y + r[row][2] * u.z;
      q30_error.add(static_cast<double>(ref - uout[row]), {u.x, u.y, u.z, q.w, q.x, q.y, q.z});
    }
  }
  matrix_error.print();
  mm_error.print();
  mm_relative.print();
  q30_error.print();
  // quat_normalize leaves each component within 1 LSB, so |q|^2 - 1 is within 4 LSB, and
  // the matrix of q is I + |q|^2 (R - I): entries within 0.5 + 2 * 4 LSB of R's, a rotated
  // vector within 0.5 sqrt(3) + 8 LSB (times |v|) plus its final rounding.
  REQUIRE(matrix_error.worst() <= 8.5);
  REQUIRE(mm_relative.worst() <= 8.9);
  REQUIRE(q30_error.worst() <= 9.4);
}

TEST_CASE("rotate applies the right-hand rule and a * b applies b first") {
  const int32_t h = RandomInputs::to_q30(std::sqrt(0.5));
  const QuatQ30 qx = {h, h, 0, 0};  // a quarter turn about +x: y -> z
  const Vec3Mm y_to = quat_rotate_mm(qx, {0, 1000, 0});
  REQUIRE((y_to.x == 0 && y_to.y == 0 && y_to.z == 1000));
  const QuatQ30 qz = {h, 0, 0, h};  // about +z: x -> y
  const QuatQ30 both = quat_multiply(qz, qx);
  const Vec3Mm x_to = quat_rotate_mm(both, {1000, 0, 0});  // qx keeps x, qz takes it to y
  REQUIRE((x_to.x == 0 && x_to.y == 1000 && x_to.z == 0));
  const Vec3Mm y_to_z = quat_rotate_mm(both, {0, 1000, 0});  // qx: y -> z, qz keeps z
  REQUIRE((y_to_z.x == 0 && y_to_z.y == 0 && y_to_z.z == 1000));
  // Saturation instead of overflow for vectors near the int32 limits.
  // An eighth turn about z takes (X, X, 0) to (0, sqrt(2) X, 0): y saturates.
  const QuatQ30 eighth = {RandomInputs::to_q30(std::cos(M_PI / 8)), 0, 0,
                          RandomInputs::to_q30(std::sin(M_PI / 8))};
  const Vec3Mm big = quat_rotate_mm(eighth, {INT32_MAX, INT32_MAX, 0});
  REQUIRE(std::abs(big.x) < 16);
  REQUIRE(big.y == INT32_MAX);
  REQUIRE(big.z == 0);
}
