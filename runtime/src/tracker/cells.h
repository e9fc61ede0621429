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

// The cells with anything in them (foreground, or the person last frame): the person step
// looks no further. Empty when row_min > row_max.
struct CellBox {
  uint32_t col_min = kCellCols, col_max = 0, row_min = kCellRows, row_max = 0;
  void add(uint32_t cc, uint32_t cr) {
    col_min = cc < col_min ? cc : col_min;
    col_max = cc > col_max ? cc : col_max;
    row_min = cr < row_min ? cr : row_min;
    row_max = cr > row_max ? cr : row_max;
  }
};

}  // namespace puppet::rt::tracker
