// The foreground step's walk over the working image cell by cell (cells.h), shared by its
// three ways of cutting (foreground_job.cpp): the cells no pixel of which can be foreground,
// most of a frame's, by a few stores several pixels at once (lanes.h); the others pixel by
// pixel through the way's own decision; and the cells' summary for the person step.
#pragma once

#include <stdint.h>

#include "tracker/cells.h"
#include "tracker/foreground_job.h"
#include "tracker/lanes.h"
#include "tracker/mask.h"
#include "tracker/tracker_format.h"
#include "tracker/tracker_math.h"

namespace puppet::rt::tracker::foreground {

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

inline Pixels pixels_of(const ForegroundJob& j) {
  return {j.depth.data, j.previous.data,   j.background.data, j.age.data,
          j.mask.data,  j.cell_flags.data, j.cell_depth.data};
}

inline uint8_t carried(uint8_t last) {
  return last == kMaskPerson ? kMaskWasPerson : kMaskNone;
}

// The mask bytes of pixels without foreground: the person's last pixels carried (the last
// frame's final mask holds 0, 1 or kMaskPerson only, so bit 1 of a byte is the person's, and
// shifted up one it is kMaskWasPerson).
constexpr uint64_t carried_bytes(uint64_t last) {
  static_assert(kMaskPerson == 2 && kMaskWasPerson == 4, "bit 1 shifted up one");
  return (last & 0x0202020202020202ull) << 1;
}

// kCount neighbouring cells (1, 2 or 4; i the first one's top left) of which no pixel is
// foreground: the mask carried, a row's 2 kCount bytes at once, and the ages restarted when
// the caller says so. Their flags, cell k's in byte k: kCellWasPerson when bit 2
// (kMaskWasPerson) is set in either row's bytes 2k, 2k + 1.
template <uint32_t kCount>
inline uint32_t quiet_cells(uint8_t* mask, uint8_t* age, uint32_t i, bool clear_age) {
  constexpr uint32_t kBytes = 2 * kCount;
  const uint64_t top = carried_bytes(lanes::load_bytes<kBytes>(mask + i));
  const uint64_t bottom = carried_bytes(lanes::load_bytes<kBytes>(mask + i + kWidth));
  lanes::store_bytes<kBytes>(mask + i, top);
  lanes::store_bytes<kBytes>(mask + i + kWidth, bottom);
  if (clear_age) {
    lanes::store_bytes<kBytes>(age + i, 0);
    lanes::store_bytes<kBytes>(age + i + kWidth, 0);
  }
  static_assert(kCellWasPerson == 2 * kMaskWasPerson, "one bit up");
  const uint64_t both = top | bottom, cells = (both | both >> 8) & 0x0004000400040004ull;
  uint32_t flags = 0;
  for (uint32_t k = 0; k < kCount; ++k) {
    flags |= static_cast<uint32_t>(cells >> (16 * k - 8 * k) << 1) &
             (uint32_t{kCellWasPerson} << (8 * k));
  }
  return flags;
}

// Bit k set when cell k of a pair has both its lanes' bit 15 set in `s` (lanes 2k, 2k + 1 of
// four pixels in a row, both rows' tests already joined).
constexpr uint32_t cells_with_both(uint64_t s) {
  return ((s & 0x80008000u) == 0x80008000u ? 1u : 0u) |
         (((s >> 32) & 0x80008000u) == 0x80008000u ? 2u : 0u);
}

// A cell's summary from its new mask bytes (`both`: the top row's pair, the bottom row's
// above it): foreground pixels counted, kCellWasPerson if any was the person's.
inline uint32_t cell_flags_of(uint32_t both) {
  static_assert(kMaskForeground == 1 && kMaskWasPerson == 4, "the bits a cell counts");
  const uint32_t count = ((both & 0x01010101u) * 0x01010101u) >> 24;  // the four bytes' sum
  return count | ((both & 0x04040404u) ? kCellWasPerson : 0);
}

// The nearest of the cell's foreground pixels (top left i; `both` as above).
inline uint32_t nearest_foreground(const uint16_t* depth, uint32_t i, uint32_t both) {
  const uint32_t at[4] = {i, i + 1, i + kWidth, i + kWidth + 1};
  uint32_t nearest = 0xFFFF;
  for (uint32_t k = 0; k < 4; ++k) {
    if (((both >> (8 * k)) & kMaskForeground) && depth[at[k]] < nearest) nearest = depth[at[k]];
  }
  return nearest;
}

// A cell's flags between the two passes of by_cells: not yet decided (no real cell's flags:
// at most 4 pixels and kCellWasPerson).
constexpr uint8_t kCellBusy = 0xFF;

// Visits the pixels cell by cell, in three passes over the cells. The first only tests, two
// cells at a time: `quiet(i)` says which cells of the pair whose top left pixel is i (bit k:
// cell k) have no pixel that can be foreground (most of a frame's), and the others are marked
// busy. The second takes the cleared ones by quiet_cells' few stores, four cells at once
// where all four are, else two, else one. The third takes the busy ones pixel by pixel,
// `decide(i, row, col)` giving pixel i's new mask value (carried bit and foreground bit).
// Each cell's result depends on its own pixels alone, so the order does not matter; kept
// apart, each pass's loop is small enough for the compiler to keep in registers (with the
// arrays' pointers and the box in locals: a byte store could alias them anywhere else). The
// mask and the cells' summary are written here.
template <typename Quiet, typename Decide>
void by_cells(const Pixels& p, CellBox* box_out, bool clear_age, const Quiet& quiet,
              const Decide& decide) {
  static_assert(kMaskForeground == 1 && kMaskWasPerson == 4, "the bits a cell counts");
  static_assert(kCellCols % 2 == 0, "cells in pairs");
  constexpr uint32_t kBusyPair = kCellBusy | kCellBusy << 8;
  uint8_t* const mask = p.mask;
  uint8_t* const age = p.age;
  uint8_t* const cell_flags = p.cell_flags;
  uint16_t* const cell_depth = p.cell_depth;
  CellBox box;
  for (uint32_t cr = 0; cr < kCellRows; ++cr) {
    for (uint32_t cc = 0; cc < kCellCols; cc += 2) {
      const uint32_t q = quiet(2 * cr * kWidth + 2 * cc);
      lanes::store_bytes<2>(cell_flags + cr * kCellCols + cc,
                            ((q & 1u) ? 0 : kCellBusy) | ((q & 2u) ? 0 : kCellBusy << 8));
    }
  }
  // The cleared cells four at once where they can be (most of a frame's), else in pairs, else
  // alone.
  static_assert(kCellCols % 4 == 0, "cells in fours");
  for (uint32_t cr = 0; cr < kCellRows; ++cr) {
    for (uint32_t cc = 0; cc < kCellCols; cc += 4) {
      const uint32_t c = cr * kCellCols + cc, i = 2 * cr * kWidth + 2 * cc;
      const uint64_t marks = lanes::load_bytes<4>(cell_flags + c);
      if (marks == 0) {
        const uint32_t flags = quiet_cells<4>(mask, age, i, clear_age);
        lanes::store_bytes<4>(cell_flags + c, flags);
        lanes::store4(cell_depth + c, 0);
        for (uint32_t k = 0; flags && k < 4; ++k) {
          if ((flags >> (8 * k)) & 0xFFu) box.add(cc + k, cr);
        }
        continue;
      }
      for (uint32_t h = 0; h < 4; h += 2) {
        const uint32_t pair = static_cast<uint32_t>(marks >> (8 * h)) & 0xFFFFu;
        if (pair == kBusyPair) continue;
        if (pair != 0) {
          // One of the two is busy: the other alone.
          const uint32_t k = h + (pair == kCellBusy ? 1 : 0);
          const uint32_t flags = quiet_cells<1>(mask, age, i + 2 * k, clear_age);
          cell_flags[c + k] = static_cast<uint8_t>(flags);
          cell_depth[c + k] = 0;
          if (flags) box.add(cc + k, cr);
          continue;
        }
        const uint32_t flags = quiet_cells<2>(mask, age, i + 2 * h, clear_age);
        lanes::store_bytes<2>(cell_flags + c + h, flags);
        cell_depth[c + h] = cell_depth[c + h + 1] = 0;
        if (flags & 0xFFu) box.add(cc + h, cr);
        if (flags >> 8) box.add(cc + h + 1, cr);
      }
    }
  }
  for (uint32_t c = 0; c < kCells; ++c) {
    if (cell_flags[c] != kCellBusy) continue;
    const uint32_t cr = pixel_row(c << 1), cc = c - cr * kCellCols;
    const uint32_t row = 2 * cr, col = 2 * cc, i = row * kWidth + col;
    const uint32_t m[4] = {decide(i, row, col), decide(i + 1, row, col + 1),
                           decide(i + kWidth, row + 1, col),
                           decide(i + kWidth + 1, row + 1, col + 1)};
    const uint32_t both = m[0] | m[1] << 8 | m[2] << 16 | m[3] << 24;
    lanes::store_bytes<2>(mask + i, both);
    lanes::store_bytes<2>(mask + i + kWidth, both >> 16);
    const uint32_t flags = cell_flags_of(both);
    cell_flags[c] = static_cast<uint8_t>(flags);
    cell_depth[c] =
        static_cast<uint16_t>((flags & kCellCountMask) ? nearest_foreground(p.depth, i, both) : 0);
    if (flags) box.add(cc, cr);
  }
  *box_out = box;
}

}  // namespace puppet::rt::tracker::foreground
