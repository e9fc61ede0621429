// The split test's integer rule, exactly as the runtime applies it (models/TRACKER-FORMAT.md,
// "Nodes"; runtime/src/tracker/tracker_format.h): probe offsets in millimetres in the plane
// of the pixel become pixel steps through a per-pixel scale, the inverse of its depth. The
// trainer grows its trees with this rule, so a trained split sends every training pixel
// where the runtime will send it.
#pragma once

#include <cstdint>

namespace puppet::trainer::tracker {

// focal / z in working pixels per millimetre, * 2^16, rounded (z in mm, > 0).
inline std::int32_t probe_scale_q16(std::int32_t focal_q16, std::int32_t z_mm) {
  return (focal_q16 + z_mm / 2) / z_mm;
}

// The pixel step of an offset of `offset_mm` at that scale (floor of the rounded product, as
// the runtime's arithmetic shift).
inline int probe_step(int offset_mm, std::int32_t scale_q16) {
  const std::int64_t p = std::int64_t{offset_mm} * scale_q16 + 32768;
  return static_cast<int>(p >= 0 ? p >> 16 : -((-p + 65535) >> 16));
}

}  // namespace puppet::trainer::tracker
