// Raw 11-bit depth to millimetres (§6), as a 2048-entry table: per pixel it is one lookup,
// no floating point, and the same table can ship to the fixed-point runtime.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace puppet::drivers::kinect {

// The device's own calibration: const_shift from command 0x16 param 0x00, four floats from
// command 0x04 (fixed parameters) starting at byte 94 of its reply.
struct DeviceCalibration {
  std::uint16_t const_shift = 0;
  float emitter_distance_cm = 0;      // IR camera to projector baseline, ~7.5
  float rgb_distance_cm = 0;          // IR to RGB camera (not needed for depth)
  float reference_distance_cm = 0;    // zero-plane distance, ~120 (the formula treats it as cm)
  float reference_pixel_size_mm = 0;  // at 1280-wide resolution, ~0.104
};

// Reads the calibration from the two replies (payload bytes). nullopt when a reply is too
// short or a value is outside a wide plausible range (then the caller uses the fallback).
std::optional<DeviceCalibration> parse_device_calibration(
    const std::vector<std::uint8_t>& fixed_params_reply,
    const std::vector<std::uint8_t>& const_shift_reply);

struct DepthToMm {
  enum class Source : std::uint8_t { Device = 1, Fallback = 2 };
  Source source = Source::Fallback;
  std::array<std::uint16_t, 2048> mm{};  // 0 = no reading
  std::string describe() const;
};

constexpr std::uint16_t kMaxDepthMm = 10000;  // beyond the sensor's range: capped

// §6a: libfreenect's formula on the device's calibration. Raw 2047 and any value the formula
// puts behind the sensor or beyond 10 m map to 0 / 10 000.
DepthToMm depth_table_from_device(const DeviceCalibration& calibration);
// §6b fallback: mm = 123.6 * tan(raw / 2842.5 + 1.1863). The tangent passes pi/2 at raw ~1093,
// beyond which the fit means nothing: those raws (and 2047) map to 0 = no reading.
DepthToMm depth_table_fallback();

// The table run backwards, for the simulated camera (kinect/sim) that sends depth taken in
// millimetres as this camera's raw values: per millimetre 0 .. kMaxDepthMm - 1, the raw
// value whose entry is nearest (the nearer raw on a tie). 2047 (no reading) for 0 and for
// depths nearer or farther than the table's readings reach, as the sensor gives no reading
// there; a capped entry (10 m) is not a reading.
std::vector<std::uint16_t> raw_for_mm_table(const DepthToMm& table);

}  // namespace puppet::drivers::kinect
