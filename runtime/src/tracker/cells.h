// The foreground at a coarser grain: 2 x 2 cells of the working image (160 x 120), which the
// foreground step writes beside the pixels' mask and the person step joins into pieces. A
// cell's flags hold how many of its four pixels are foreground and whether any was the
// person's in the last frame; its depth is the nearest of its foreground pixels' (0 when it
// has none).
#pragma once

#include <stdint.h>

namespace puppet::rt::tracker {

constexpr uint32_t kCellCols = 160, kCellRows = 120;
constexpr uint32_t kCells = kCellCols * kCellRows;

constexpr uint8_t kCellCountMask = 7;  // foreground pixels of the cell, 0..4
constexpr uint8_t kCellWasPerson = 8;  // one of them was the person's last frame

}  // namespace puppet::rt::tracker
