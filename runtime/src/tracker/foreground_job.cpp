#include "tracker/foreground_job.h"

#include "tracker/foreground_cells.h"

namespace puppet::rt::tracker {
namespace {

constexpr uint32_t kPixels = uint32_t{kWidth} * kHeight;

using foreground::by_cells;
using foreground::carried;
using foreground::cells_with_both;
using foreground::Pixels;
using foreground::pixels_of;

// Two readings that agree within the margin (both there).
bool agree(uint32_t a, uint32_t b, uint32_t margin) {
  return a != 0 && b != 0 && (a > b ? a - b : b - a) <= margin;
}

uint32_t nearer(uint32_t a, uint32_t b) {
  return a < b ? a : b;
}

void learn(const ForegroundJob& j) {
  const Pixels p = pixels_of(j);
  const uint32_t margin = j.margin_mm;
  // Every pixel may grow the background: no cell is passed over.
  const auto none = [](uint32_t) { return 0u; };
  by_cells(p, j.box, true, none, [p, margin](uint32_t i, uint32_t, uint32_t) {
    const uint32_t z = p.depth[i], zp = p.previous[i];
    if (agree(z, zp, margin) && nearer(z, zp) > p.background[i]) {
      p.background[i] = static_cast<uint16_t>(nearer(z, zp));
    }
    p.age[i] = 0;
    return carried(p.mask[i]);
  });
}

void cut_by_source(const ForegroundJob& j) {
  const Pixels p = pixels_of(j);
  // No reading in the cell: nothing there (the ages are the background's, left alone). Depths
  // are at most 8000, below 2^15 (lanes::nonzero).
  const auto empty = [depth = p.depth](uint32_t i) {
    const uint64_t any = lanes::load4(depth + i) | lanes::load4(depth + i + kWidth);
    return cells_with_both(~lanes::nonzero(any));
  };
  by_cells(p, j.box, false, empty, [p](uint32_t i, uint32_t, uint32_t) {
    return static_cast<uint8_t>(carried(p.mask[i]) | (p.depth[i] ? kMaskForeground : 0));
  });
}

// The floor test: a pixel at (col, row) and depth z lies within the margin of the plane when
// z * (base + per_row * row + per_col * col) < limit (floor_plane.h).
// The plane's terms are held here, not read through the plane: a byte store (the mask's, an
// age) could alias it, and would make the compiler read them again for every pixel.
struct FloorTest {
  bool on = false;
  int64_t base_q30 = 0, per_row_q30 = 0, per_col_q30 = 0, limit_q30 = 0;
  bool below(uint32_t z, uint32_t row, uint32_t col) const {
    if (!on) return false;
    const int64_t g = base_q30 + per_row_q30 * row + per_col_q30 * col;
    return int64_t{z} * g < limit_q30;
  }
};

// The still test below for four pixels at once: bit 15 of lane k set when pixel k is still.
// Depths and backgrounds are at most 8000 (the depth range's limit) and the margin at most
// 2000, so u = z + 2^14 + margin - bg lies in [8385, 26384] and every step stays inside a
// lane: u + 2^14 reaches 2^15 exactly when z >= bg - margin, and 3 2^14 + 2 margin - u does
// exactly when z <= bg + margin.
struct StillLanes {
  uint64_t base, high;  // 2^14 + margin and 3 2^14 + 2 margin, in every lane
  explicit StillLanes(uint32_t margin)
      : base(lanes::spread((1u << 14) + margin)),
        high(lanes::spread(3u * (1u << 14) + 2 * margin)) {}
  uint64_t of(uint64_t z, uint64_t bg) const {
    const uint64_t u = z + base - bg;
    const uint64_t near = (u + lanes::spread(1u << 14)) & (high - u);
    return (~lanes::nonzero(z) | (lanes::nonzero(bg) & near)) & lanes::kHigh;
  }
};

void cut_by_background(const ForegroundJob& j) {
  const Pixels p = pixels_of(j);
  const uint32_t margin = j.margin_mm;
  const bool slow_tick = j.slow_tick;
  FloorTest floor;
  if (j.floor && j.floor->valid) {
    const FloorPlane& f = *j.floor;
    // floor(z g / 2^30) - offset < margin  <=>  z g < (margin + offset) 2^30.
    floor = {true, f.base_q30, f.per_row_q30, f.per_col_q30,
             (int64_t{j.floor_margin_mm} + f.offset_mm) * (int64_t{1} << 30)};
  }
  // bg - margin <= z <= bg + margin in one unsigned compare (below, it wraps past 2 margin):
  // at the background (most of the room, most frames), nothing is foreground or learned. No
  // reading (z = 0) is not foreground either.
  const auto still = [p, margin](uint32_t i) {
    const uint32_t z = p.depth[i], bg = p.background[i];
    return (z + margin - bg <= 2 * margin && bg != 0) || z == 0;
  };
  // The same test, four pixels a row at once.
  const StillLanes still4(margin);
  const auto quiet = [depth = p.depth, background = p.background, still4](uint32_t i) {
    const uint64_t top = still4.of(lanes::load4(depth + i), lanes::load4(background + i));
    const uint64_t bottom =
        still4.of(lanes::load4(depth + i + kWidth), lanes::load4(background + i + kWidth));
    return cells_with_both(top & bottom);
  };
  by_cells(p, j.box, true, quiet,
           [p, margin, slow_tick, floor, still](uint32_t i, uint32_t row, uint32_t col) {
             const uint8_t last = carried(p.mask[i]);
             if (still(i)) {
               p.age[i] = 0;
               return last;
             }
             const uint32_t z = p.depth[i];
             uint32_t bg = p.background[i];
             const uint32_t zp = p.previous[i];
             const bool stable = agree(z, zp, margin);
             if (stable && bg != 0 && nearer(z, zp) > bg + margin) {
               bg = nearer(z, zp);  // what stood here has gone
               p.background[i] = static_cast<uint16_t>(bg);
             }
             bool fg = (bg == 0 || z + margin < bg) && !floor.below(z, row, col);
             if (fg && stable) {
               // The person's pixels age on slow ticks only: eight times slower.
               if ((last == kMaskNone || slow_tick) && ++p.age[i] >= kAdoptFrames) {
                 p.background[i] = static_cast<uint16_t>(z);  // it stayed: part of the room now
                 p.age[i] = 0;
                 fg = false;
               }
             } else {
               p.age[i] = 0;
             }
             return static_cast<uint8_t>(last | (fg ? kMaskForeground : 0));
           });
}

}  // namespace

bool ForegroundJob::Validate() const {
  const bool sizes = depth.size >= kPixels && previous.size >= kPixels &&
                     background.size >= kPixels && age.size >= kPixels && mask.size >= kPixels &&
                     cell_flags.size >= kCells && cell_depth.size >= kCells;
  return sizes && depth.data && previous.data && background.data && age.data && mask.data &&
         cell_flags.data && cell_depth.data && box && margin_mm >= 1 && margin_mm <= 2000;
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
