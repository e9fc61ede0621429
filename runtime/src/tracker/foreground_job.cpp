#include "tracker/foreground_job.h"

#include "tracker/mask.h"
#include "tracker/tracker_format.h"

namespace puppet::rt::tracker {
namespace {

constexpr uint32_t kPixels = uint32_t{kWidth} * kHeight;

uint8_t carried(uint8_t last) {
  return last == kMaskPerson ? kMaskWasPerson : kMaskNone;
}

// Two readings that agree within the margin (both there).
bool agree(uint16_t a, uint16_t b, uint16_t margin) {
  if (a == 0 || b == 0) return false;
  return (a > b ? a - b : b - a) <= margin;
}

uint16_t nearer(uint16_t a, uint16_t b) {
  return a < b ? a : b;
}

void learn(const ForegroundJob& j) {
  for (uint32_t i = 0; i < kPixels; ++i) {
    const uint16_t z = j.depth[i], zp = j.previous[i];
    if (agree(z, zp, j.margin_mm) && nearer(z, zp) > j.background[i]) {
      j.background[i] = nearer(z, zp);
    }
    j.age[i] = 0;
    j.mask[i] = carried(j.mask[i]);
  }
}

void cut_by_source(const ForegroundJob& j) {
  for (uint32_t i = 0; i < kPixels; ++i) {
    j.mask[i] = static_cast<uint8_t>(carried(j.mask[i]) | (j.depth[i] ? kMaskForeground : 0));
  }
}

// The frame after learning: one pixel's background kept up and its foreground decided.
// `on_floor` says whether the pixel lies within the floor margin of the plane.
template <typename OnFloor>
bool foreground_at(const ForegroundJob& j, uint32_t i, const OnFloor& on_floor) {
  const uint16_t z = j.depth[i], zp = j.previous[i];
  const bool was_person = j.mask[i] == kMaskPerson;
  if (z == 0) {
    j.age[i] = 0;
    return false;
  }
  uint16_t bg = j.background[i];
  const bool stable = agree(z, zp, j.margin_mm);
  if (stable && bg != 0 && nearer(z, zp) > uint32_t{bg} + j.margin_mm) {
    bg = nearer(z, zp);  // what stood here has gone
    j.background[i] = bg;
  }
  bool fg = bg == 0 || uint32_t{z} + j.margin_mm < bg;
  if (fg && on_floor(z)) fg = false;
  if (fg && stable) {
    if ((!was_person || j.slow_tick) && ++j.age[i] >= kAdoptFrames) {  // part of the room now
      j.background[i] = z;
      j.age[i] = 0;
      fg = false;
    }
  } else {
    j.age[i] = 0;
  }
  return fg;
}

void cut_by_background(const ForegroundJob& j) {
  const FloorPlane* f = j.floor && j.floor->valid ? j.floor : nullptr;
  // Below floor(z g / 2^30) - offset < margin  <=>  z g < (margin + offset) 2^30.
  const int64_t limit_q30 =
      f ? (int64_t{j.floor_margin_mm} + f->offset_mm) * (int64_t{1} << 30) : 0;
  for (uint32_t row = 0; row < kHeight; ++row) {
    const int64_t row_q30 = f ? f->base_q30 + f->per_row_q30 * row : 0;
    for (uint32_t col = 0; col < kWidth; ++col) {
      const uint32_t i = row * kWidth + col;
      const auto on_floor = [&](uint16_t z) {
        return f && int64_t{z} * (row_q30 + f->per_col_q30 * col) < limit_q30;
      };
      const bool fg = foreground_at(j, i, on_floor);
      j.mask[i] = static_cast<uint8_t>(carried(j.mask[i]) | (fg ? kMaskForeground : 0));
    }
  }
}

}  // namespace

bool ForegroundJob::Validate() const {
  const bool sizes = depth.size >= kPixels && previous.size >= kPixels &&
                     background.size >= kPixels && age.size >= kPixels && mask.size >= kPixels;
  return sizes && depth.data && previous.data && background.data && age.data && mask.data &&
         margin_mm >= 1;
}

bool ForegroundJob::Run() const {
  if (!Validate()) return false;
  if (background_removed) {
    cut_by_source(*this);
  } else if (learning) {
    learn(*this);
  } else {
    cut_by_background(*this);
  }
  return true;
}

}  // namespace puppet::rt::tracker
