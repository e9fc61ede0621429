#include "tracker/foreground_job.h"

#include "tracker/lanes.h"
#include "tracker/mask.h"
#include "tracker/tracker_format.h"
#include "tracker/tracker_math.h"

namespace puppet::rt::tracker {
namespace {

constexpr uint32_t kPixels = uint32_t{kWidth} * kHeight;

// The job's arrays as plain pointers held in locals: a store through the mask's bytes may
// alias anything, and through the job's spans it would make the compiler reload every
// pointer after every pixel.
struct Pixels {
  const uint16_t* depth;
  const uint16_t* previous;
  uint16_t* background;
  uint8_t* age;
  uint8_t* mask;
  uint8_t* cell_flags;
  uint16_t* cell_depth;
};

Pixels pixels_of(const ForegroundJob& j) {
  return {j.depth.data, j.previous.data,   j.background.data, j.age.data,
          j.mask.data,  j.cell_flags.data, j.cell_depth.data};
}

uint8_t carried(uint8_t last) {
  return last == kMaskPerson ? kMaskWasPerson : kMaskNone;
}

// Two pixels side by side (a cell's row) as one number: their two bytes, or stored from one
// (byte by byte, as lanes.h's loads and stores go).
uint32_t pair_at(const uint8_t* p) {
  return p[0] | uint32_t{p[1]} << 8;
}

void set_pair(uint8_t* p, uint32_t v) {
  p[0] = static_cast<uint8_t>(v);
  p[1] = static_cast<uint8_t>(v >> 8);
}

// The mask bytes of pixels without foreground: the person's last pixels carried (the last
// frame's final mask holds 0, 1 or kMaskPerson only, so bit 1 of a byte is the person's, and
// shifted up one it is kMaskWasPerson).
constexpr uint32_t carried_bytes(uint32_t last) {
  static_assert(kMaskPerson == 2 && kMaskWasPerson == 4, "bit 1 shifted up one");
  return (last & 0x02020202u) << 1;
}

// A cell of which no pixel is foreground: the mask carried, a row's pair at once, and the
// ages restarted when the caller says so. Its flags.
inline uint32_t quiet_cell(const Pixels& p, uint32_t i, bool clear_age) {
  const uint32_t top = carried_bytes(pair_at(p.mask + i));
  const uint32_t bottom = carried_bytes(pair_at(p.mask + i + kWidth));
  set_pair(p.mask + i, top);
  set_pair(p.mask + i + kWidth, bottom);
  if (clear_age) {
    set_pair(p.age + i, 0);
    set_pair(p.age + i + kWidth, 0);
  }
  return (top | bottom) != 0 ? kCellWasPerson : 0;
}

// Two neighbouring such cells (i the left one's top left), four pixels a row at once. Their
// flags: the left cell's, and the right one's shifted up 8.
inline uint32_t quiet_cells(const Pixels& p, uint32_t i, bool clear_age) {
  const uint32_t top = carried_bytes(lanes::load4(p.mask + i));
  const uint32_t bottom = carried_bytes(lanes::load4(p.mask + i + kWidth));
  lanes::store4(p.mask + i, top);
  lanes::store4(p.mask + i + kWidth, bottom);
  if (clear_age) {
    lanes::store4(p.age + i, 0);
    lanes::store4(p.age + i + kWidth, 0);
  }
  const uint32_t both = top | bottom;
  return ((both & 0xFFFFu) != 0 ? kCellWasPerson : 0) | ((both >> 16) != 0 ? kCellWasPerson : 0)
                                                            << 8;
}

// Bit k set when cell k of a pair has both its lanes' bit 15 set in `s` (lanes 2k, 2k + 1 of
// four pixels in a row, both rows' tests already joined).
constexpr uint32_t cells_with_both(uint64_t s) {
  return ((s & 0x80008000u) == 0x80008000u ? 1u : 0u) |
         (((s >> 32) & 0x80008000u) == 0x80008000u ? 2u : 0u);
}

// Two readings that agree within the margin (both there).
bool agree(uint32_t a, uint32_t b, uint32_t margin) {
  return a != 0 && b != 0 && (a > b ? a - b : b - a) <= margin;
}

uint32_t nearer(uint32_t a, uint32_t b) {
  return a < b ? a : b;
}

uint32_t nearest_foreground(const Pixels& p, const uint32_t (&at)[4], const uint8_t (&m)[4]) {
  uint32_t nearest = 0xFFFF;
  for (uint32_t k = 0; k < 4; ++k) {
    if ((m[k] & kMaskForeground) && p.depth[at[k]] < nearest) nearest = p.depth[at[k]];
  }
  return nearest;
}

// A cell's flags between the two passes of by_cells: not yet decided (no real cell's flags:
// at most 4 pixels and kCellWasPerson).
constexpr uint8_t kCellBusy = 0xFF;

// A cell `quiet` cleared: its stores and summary.
inline void quiet_one(const Pixels& p, CellBox* box, bool clear_age, uint32_t cc, uint32_t cr) {
  const uint32_t c = cr * kCellCols + cc;
  const uint32_t flags = quiet_cell(p, 2 * cr * kWidth + 2 * cc, clear_age);
  p.cell_flags[c] = static_cast<uint8_t>(flags);
  p.cell_depth[c] = 0;
  if (flags) box->add(cc, cr);
}

// Visits the pixels cell by cell, in three passes over the cells, in pairs of neighbours
// where they can be. The first only tests: `quiet(i)` says which cells of the pair whose
// top left pixel is i (bit k: cell k) have no pixel that can be foreground (most of a
// frame's), and the others are marked busy. The second takes the cleared ones by
// quiet_cells' few stores (a pair at once when both are). The third takes the busy ones
// pixel by pixel, `decide(i, row, col)` giving pixel i's new mask value (carried bit and
// foreground bit). Each cell's result depends on its own pixels alone, so the order does not
// matter; kept apart, each pass's loop is small enough for the compiler to keep in
// registers. The mask and the cells' summary are written here.
template <typename Quiet, typename Decide>
void by_cells(const Pixels& p, CellBox* box, bool clear_age, const Quiet& quiet,
              const Decide& decide) {
  *box = CellBox{};
  static_assert(kMaskForeground == 1 && kMaskWasPerson == 4, "the bits a cell counts");
  static_assert(kCellCols % 2 == 0, "cells in pairs");
  constexpr uint32_t kBusyPair = kCellBusy | kCellBusy << 8;
  for (uint32_t cr = 0; cr < kCellRows; ++cr) {
    for (uint32_t cc = 0; cc < kCellCols; cc += 2) {
      const uint32_t q = quiet(2 * cr * kWidth + 2 * cc);
      set_pair(p.cell_flags + cr * kCellCols + cc,
               ((q & 1u) ? 0 : kCellBusy) | ((q & 2u) ? 0 : kCellBusy << 8));
    }
  }
  for (uint32_t cr = 0; cr < kCellRows; ++cr) {
    for (uint32_t cc = 0; cc < kCellCols; cc += 2) {
      const uint32_t c = cr * kCellCols + cc, marks = pair_at(p.cell_flags + c);
      if (marks == kBusyPair) continue;
      if (marks != 0) {
        if (marks == kCellBusy << 8) quiet_one(p, box, clear_age, cc, cr);
        if (marks == kCellBusy) quiet_one(p, box, clear_age, cc + 1, cr);
        continue;
      }
      const uint32_t flags = quiet_cells(p, 2 * cr * kWidth + 2 * cc, clear_age);
      set_pair(p.cell_flags + c, flags);
      p.cell_depth[c] = p.cell_depth[c + 1] = 0;
      if (flags & 0xFFu) box->add(cc, cr);
      if (flags >> 8) box->add(cc + 1, cr);
    }
  }
  for (uint32_t c = 0; c < kCells; ++c) {
    if (p.cell_flags[c] != kCellBusy) continue;
    const uint32_t cr = pixel_row(c << 1), cc = c - cr * kCellCols;
    const uint32_t row = 2 * cr, col = 2 * cc, i = row * kWidth + col;
    const uint32_t at[4] = {i, i + 1, i + kWidth, i + kWidth + 1};
    const uint8_t m[4] = {decide(at[0], row, col), decide(at[1], row, col + 1),
                          decide(at[2], row + 1, col), decide(at[3], row + 1, col + 1)};
    uint32_t flags = 0;
    for (uint32_t k = 0; k < 4; ++k) {
      p.mask[at[k]] = m[k];
      flags += m[k] & kMaskForeground;
    }
    if ((m[0] | m[1] | m[2] | m[3]) & kMaskWasPerson) flags |= kCellWasPerson;
    p.cell_flags[c] = static_cast<uint8_t>(flags);
    p.cell_depth[c] =
        static_cast<uint16_t>((flags & kCellCountMask) ? nearest_foreground(p, at, m) : 0);
    if (flags) box->add(cc, cr);
  }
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
  const auto empty = [p](uint32_t i) {
    const uint64_t any = lanes::load4(p.depth + i) | lanes::load4(p.depth + i + kWidth);
    return cells_with_both(~lanes::nonzero(any));
  };
  by_cells(p, j.box, false, empty, [p](uint32_t i, uint32_t, uint32_t) {
    return static_cast<uint8_t>(carried(p.mask[i]) | (p.depth[i] ? kMaskForeground : 0));
  });
}

// The floor test: a pixel at (col, row) and depth z lies within the margin of the plane when
// z * (base + per_row * row + per_col * col) < limit (floor_plane.h).
struct FloorTest {
  const FloorPlane* plane = nullptr;
  int64_t limit_q30 = 0;
  bool below(uint32_t z, uint32_t row, uint32_t col) const {
    if (!plane) return false;
    const int64_t g = plane->base_q30 + plane->per_row_q30 * row + plane->per_col_q30 * col;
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
    floor.plane = j.floor;
    // floor(z g / 2^30) - offset < margin  <=>  z g < (margin + offset) 2^30.
    floor.limit_q30 = (int64_t{j.floor_margin_mm} + j.floor->offset_mm) * (int64_t{1} << 30);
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
  const auto quiet = [p, still4](uint32_t i) {
    const uint64_t top = still4.of(lanes::load4(p.depth + i), lanes::load4(p.background + i));
    const uint64_t bottom =
        still4.of(lanes::load4(p.depth + i + kWidth), lanes::load4(p.background + i + kWidth));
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
