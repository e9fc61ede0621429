#include "kinect/depth_to_mm.h"

#include <cmath>
#include <cstring>
#include <utility>

#include "kinect/protocol.h"

namespace puppet::drivers::kinect {
namespace {

float little_endian_float(const std::uint8_t* p) {
  const std::uint32_t bits =
      static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
      static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

bool within(float v, float low, float high) {
  return std::isfinite(v) && v >= low && v <= high;
}

std::uint16_t to_table_value(double mm) {
  if (!std::isfinite(mm) || mm <= 0) return 0;
  if (mm >= kMaxDepthMm) return kMaxDepthMm;
  return static_cast<std::uint16_t>(std::lround(mm));
}

}  // namespace

std::optional<DeviceCalibration> parse_device_calibration(
    const std::vector<std::uint8_t>& fixed_params_reply,
    const std::vector<std::uint8_t>& const_shift_reply) {
  if (fixed_params_reply.size() < kFixedParamsFloatsAt + 16 || const_shift_reply.size() < 4) {
    return std::nullopt;
  }
  DeviceCalibration c;
  // The const-shift reply starts with one word; the value is the word after it.
  c.const_shift = static_cast<std::uint16_t>(const_shift_reply[2] | const_shift_reply[3] << 8);
  const std::uint8_t* f = fixed_params_reply.data() + kFixedParamsFloatsAt;
  c.emitter_distance_cm = little_endian_float(f);
  c.rgb_distance_cm = little_endian_float(f + 4);
  c.reference_distance_cm = little_endian_float(f + 8);
  c.reference_pixel_size_mm = little_endian_float(f + 12);
  // Ranges around the typical values, wide enough for unit-to-unit spread, narrow enough to
  // catch a reply whose layout is not what §2 says (bytes of another field, zeros).
  if (!within(c.emitter_distance_cm, 1, 20) || !within(c.reference_distance_cm, 30, 300) ||
      !within(c.reference_pixel_size_mm, 0.01f, 1.0f) || c.const_shift > 2047) {
    return std::nullopt;
  }
  return c;
}

DepthToMm depth_table_from_device(const DeviceCalibration& c) {
  DepthToMm table;
  table.source = DepthToMm::Source::Device;
  for (int raw = 0; raw < kDepthRawValues; ++raw) {
    if (raw == kDepthNoReading) continue;  // stays 0
    const double ref_x = (raw - 4.0 * c.const_shift) / 4.0 - 0.375;
    const double metric = ref_x * c.reference_pixel_size_mm;
    const double denominator = c.emitter_distance_cm - metric;
    if (denominator <= 0) {
      table.mm[static_cast<std::size_t>(raw)] = kMaxDepthMm;  // at or past infinity
      continue;
    }
    const double mm =
        10.0 * (metric * c.reference_distance_cm / denominator + c.reference_distance_cm);
    table.mm[static_cast<std::size_t>(raw)] = to_table_value(mm);
  }
  return table;
}

DepthToMm depth_table_fallback() {
  DepthToMm table;
  table.source = DepthToMm::Source::Fallback;
  for (int raw = 0; raw < kDepthRawValues; ++raw) {
    if (raw == kDepthNoReading) continue;
    const double angle = raw / 2842.5 + 1.1863;
    if (angle >= 1.5707963267948966) continue;  // past the tangent's pole: no reading
    table.mm[static_cast<std::size_t>(raw)] = to_table_value(123.6 * std::tan(angle));
  }
  return table;
}

std::string DepthToMm::describe() const {
  return source == Source::Device ? "device calibration (protocol doc 6a)"
                                  : "fallback fit 123.6*tan(raw/2842.5+1.1863) (protocol doc 6b)";
}

std::vector<std::uint16_t> raw_for_mm_table(const DepthToMm& table) {
  std::vector<std::uint16_t> raw(kMaxDepthMm, kDepthNoReading);
  // The readings in raw order; both tables grow with raw (disparity), so one pass pairs each
  // millimetre with its nearest reading.
  std::vector<std::pair<int, int>> readings;  // (mm, raw)
  for (int r = 0; r < kDepthRawValues; ++r) {
    const int mm = table.mm[static_cast<std::size_t>(r)];
    if (mm == 0 || mm >= kMaxDepthMm) continue;
    if (!readings.empty() && mm < readings.back().first) continue;  // never seen; kept safe
    readings.emplace_back(mm, r);
  }
  if (readings.empty()) return raw;
  std::size_t at = 0;
  for (int mm = readings.front().first; mm <= readings.back().first; ++mm) {
    while (at + 1 < readings.size() && readings[at + 1].first <= mm) ++at;
    std::size_t best = at;
    if (at + 1 < readings.size() && readings[at + 1].first - mm < mm - readings[at].first) {
      best = at + 1;
    }
    raw[static_cast<std::size_t>(mm)] = static_cast<std::uint16_t>(readings[best].second);
  }
  return raw;
}

}  // namespace puppet::drivers::kinect
