#include "export/quantise.h"

#include <cmath>
#include <stdexcept>

namespace puppet::trainer {

std::int32_t to_fixed(double x, int frac_bits, const std::string& what) {
  const double scaled = std::round(std::ldexp(x, frac_bits));
  if (!std::isfinite(scaled) || scaled > 2147483647.0 || scaled < -2147483648.0) {
    throw std::invalid_argument(what + ": " + std::to_string(x) + " does not fit the model's " +
                                "format (2^" + std::to_string(31 - frac_bits) + " at most)");
  }
  return static_cast<std::int32_t>(scaled);
}

rt::QuatQ30 to_quat_q30(const formats::Quat& q) {
  const formats::Quat u = formats::normalized(q);
  return {to_fixed(u.w, 30, "quaternion"), to_fixed(u.x, 30, "quaternion"),
          to_fixed(u.y, 30, "quaternion"), to_fixed(u.z, 30, "quaternion")};
}

rt::ClipKeyRecord to_clip_key(const formats::Quat& q) {
  formats::Quat u = formats::normalized(q);
  if (u.w < 0) u = {-u.w, -u.x, -u.y, -u.z};
  const auto q15 = [](double c) {
    const double r = std::round(c * 32768);
    return static_cast<std::int16_t>(r > 32767 ? 32767 : (r < -32767 ? -32767 : r));
  };
  return {q15(u.w), q15(u.x), q15(u.y), q15(u.z)};
}

rt::Vec3Q30 to_vec_q30(double x, double y, double z) {
  return {to_fixed(x, 30, "unit vector"), to_fixed(y, 30, "unit vector"),
          to_fixed(z, 30, "unit vector")};
}

rt::Vec3Mm to_mm(const formats::Vec3& v, const std::string& what) {
  return {to_fixed(v.x, 0, what), to_fixed(v.y, 0, what), to_fixed(v.z, 0, what)};
}

}  // namespace puppet::trainer
