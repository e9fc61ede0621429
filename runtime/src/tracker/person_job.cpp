#include "tracker/person_job.h"

#include "fixed/reciprocal.h"
#include "tracker/mask.h"
#include "tracker/tracker_format.h"

namespace puppet::rt::tracker {
namespace {

constexpr uint8_t kCellCountMask = 7;  // foreground pixels of the cell, 0..4
constexpr uint8_t kCellWasPerson = 8;  // one of them was the person's last frame
constexpr uint16_t kNoCandidate = 0xFFFF;

uint32_t difference(uint16_t a, uint16_t b) {
  return a > b ? a - b : b - a;
}

// Each cell's foreground count, nearest foreground depth and last-frame person flag.
void make_cells(const PersonJob& j) {
  for (uint32_t cr = 0; cr < kCellRows; ++cr) {
    for (uint32_t cc = 0; cc < kCellCols; ++cc) {
      const uint32_t top = 2 * cr * kWidth + 2 * cc;
      const uint32_t pixels[4] = {top, top + 1, top + kWidth, top + kWidth + 1};
      uint8_t flags = 0;
      uint16_t nearest = 0xFFFF;
      for (uint32_t p : pixels) {
        const uint8_t m = j.mask[p];
        if (m & kMaskWasPerson) flags |= kCellWasPerson;
        if (!(m & kMaskForeground)) continue;
        ++flags;
        if (j.depth[p] < nearest) nearest = j.depth[p];
      }
      const uint32_t c = cr * kCellCols + cc;
      j.cell_flags[c] = flags;
      j.cell_depth[c] = (flags & kCellCountMask) ? nearest : 0;
    }
  }
}

bool foreground_cell(const PersonJob& j, uint32_t c) {
  return (j.cell_flags[c] & kCellCountMask) != 0;
}

// Union-find with the smaller index as the root: every parent index is at most its child's,
// so one pass in index order flattens every cell to its root.
uint32_t find(uint16_t* parent, uint32_t c) {
  while (parent[c] != c) {
    parent[c] = parent[parent[c]];
    c = parent[c];
  }
  return c;
}

void unite(uint16_t* parent, uint32_t a, uint32_t b) {
  const uint32_t ra = find(parent, a), rb = find(parent, b);
  if (ra < rb) parent[rb] = static_cast<uint16_t>(ra);
  if (rb < ra) parent[ra] = static_cast<uint16_t>(rb);
}

bool joins(const PersonJob& j, uint32_t a, uint32_t b) {
  return foreground_cell(j, b) && difference(j.cell_depth[a], j.cell_depth[b]) <= j.join_depth_mm;
}

void join_cells(const PersonJob& j) {
  uint16_t* parent = j.cell_parent.data;
  for (uint32_t cr = 0; cr < kCellRows; ++cr) {
    for (uint32_t cc = 0; cc < kCellCols; ++cc) {
      const uint32_t c = cr * kCellCols + cc;
      j.cell_size[c] = 0;
      if (!foreground_cell(j, c)) continue;
      parent[c] = static_cast<uint16_t>(c);
      if (cc > 0 && joins(j, c, c - 1)) unite(parent, c, c - 1);
      if (cr > 0 && joins(j, c, c - kCellCols)) unite(parent, c, c - kCellCols);
    }
  }
  for (uint32_t c = 0; c < kCells; ++c) {
    if (!foreground_cell(j, c)) continue;
    parent[c] = parent[parent[c]];
    const uint32_t size = j.cell_size[parent[c]] + (j.cell_flags[c] & kCellCountMask);
    j.cell_size[parent[c]] = static_cast<uint16_t>(size > 0xFFFF ? 0xFFFF : size);
  }
}

// The candidates, measured; each root's cell_size becomes its candidate index (or none).
uint32_t measure(const PersonJob& j) {
  uint32_t n = 0;
  for (uint32_t c = 0; c < kCells; ++c) {
    if (!foreground_cell(j, c) || j.cell_parent[c] != c) continue;
    const uint16_t pixels = j.cell_size[c];
    j.cell_size[c] = kNoCandidate;
    if (pixels < j.min_person_pixels || n == kMaxCandidates) continue;
    j.candidates[n] = {static_cast<uint16_t>(c), pixels, 0, 0, 0, 0, 0};
    j.cell_size[c] = static_cast<uint16_t>(n++);
  }
  for (uint32_t cr = 0; cr < kCellRows; ++cr) {
    for (uint32_t cc = 0; cc < kCellCols; ++cc) {
      const uint32_t c = cr * kCellCols + cc;
      if (!foreground_cell(j, c)) continue;
      const uint16_t id = j.cell_size[j.cell_parent[c]];
      if (id == kNoCandidate) continue;
      Candidate& k = j.candidates[id];
      ++k.cells;
      if (j.cell_flags[c] & kCellWasPerson) ++k.overlap;
      k.sum_col += cc;
      k.sum_row += cr;
      k.sum_depth += j.cell_depth[c];
    }
  }
  return n;
}

uint32_t mean_depth(const Candidate& k) {
  return divide_floor(k.sum_depth, k.cells);
}

Vec3Mm centroid(const PersonJob& j, const Candidate& k) {
  // Cell (cc, cr) covers pixels 2 cc, 2 cc + 1: its centre is near pixel 2 cc.
  const int32_t col = static_cast<int32_t>(divide_rounded(2ull * k.sum_col, k.cells));
  const int32_t row = static_cast<int32_t>(divide_rounded(2ull * k.sum_row, k.cells));
  return surface_point(j.camera, col, row, static_cast<int32_t>(mean_depth(k)));
}

int64_t distance_squared(const Vec3Mm& a, const Vec3Mm& b) {
  const int64_t dx = int64_t{a.x} - b.x, dy = int64_t{a.y} - b.y, dz = int64_t{a.z} - b.z;
  return dx * dx + dy * dy + dz * dz;
}

int32_t nearest_candidate(const PersonJob& j, uint32_t n) {
  int32_t best = -1;
  uint32_t best_depth = 0;
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t d = mean_depth(j.candidates[i]);
    if (best < 0 || d < best_depth) best = static_cast<int32_t>(i), best_depth = d;
  }
  return best;
}

// The followed person among the candidates, or -1.
int32_t followed_candidate(const PersonJob& j, uint32_t n) {
  int32_t best = -1;
  uint32_t best_overlap = 0;
  for (uint32_t i = 0; i < n; ++i) {
    if (j.candidates[i].overlap > best_overlap) {
      best = static_cast<int32_t>(i);
      best_overlap = j.candidates[i].overlap;
    }
  }
  if (best >= 0) return best;
  // None overlaps (a fast move, a dropped frame): the nearest centroid within the gate.
  int64_t best_distance = 0;
  for (uint32_t i = 0; i < n; ++i) {
    const int64_t d = distance_squared(centroid(j, j.candidates[i]), j.state->centroid);
    const bool better = best < 0 ? d <= int64_t{kFollowGateMm} * kFollowGateMm : d < best_distance;
    if (better) best = static_cast<int32_t>(i), best_distance = d;
  }
  return best;
}

// Who the person is this frame (a candidate index or -1); updates the state and the result.
int32_t choose(const PersonJob& j, uint32_t n) {
  PersonState& s = *j.state;
  PersonResult& r = *j.result;
  int32_t chosen = -1;
  if (s.following) {
    chosen = followed_candidate(j, n);
    if (chosen < 0 && ++s.lost > j.lost_frames) {
      s.following = false;
      r.let_go = true;
    }
  }
  if (!s.following) {
    chosen = nearest_candidate(j, n);
    r.picked_up = chosen >= 0;
  }
  if (chosen >= 0) {
    s.following = true;
    s.lost = 0;
    s.centroid = centroid(j, j.candidates[static_cast<uint32_t>(chosen)]);
    r.found = true;
  }
  return chosen;
}

void write_mask(const PersonJob& j, int32_t chosen) {
  const uint32_t root = chosen >= 0 ? j.candidates[static_cast<uint32_t>(chosen)].root : kCells;
  PersonResult& r = *j.result;
  uint32_t col_min = kWidth, col_max = 0, row_min = kHeight, row_max = 0;
  for (uint32_t row = 0; row < kHeight; ++row) {
    for (uint32_t col = 0; col < kWidth; ++col) {
      const uint32_t p = row * kWidth + col;
      const uint16_t z = j.depth[p];
      uint8_t m = kMaskNone;
      uint16_t person = j.probe_far_mm;
      if (j.mask[p] & kMaskForeground) {
        const uint32_t c = (row >> 1) * kCellCols + (col >> 1);
        m = kMaskForeground;
        if (j.cell_parent[c] == root && difference(z, j.cell_depth[c]) <= j.join_depth_mm) {
          m = kMaskPerson;
          person = z;
          ++r.pixels;
          if (col < col_min) col_min = col;
          if (col > col_max) col_max = col;
          if (row < row_min) row_min = row;
          row_max = row;
        }
      }
      j.mask[p] = m;
      j.person_depth[p] = person;
    }
  }
  if (r.pixels == 0) return;
  r.col_min = static_cast<uint16_t>(col_min);
  r.col_max = static_cast<uint16_t>(col_max);
  r.row_min = static_cast<uint16_t>(row_min);
  r.row_max = static_cast<uint16_t>(row_max);
}

}  // namespace

bool PersonJob::Validate() const {
  constexpr uint32_t kPixels = uint32_t{kWidth} * kHeight;
  return depth.data && depth.size >= kPixels && mask.data && mask.size >= kPixels &&
         person_depth.data && person_depth.size >= kPixels && cell_depth.data &&
         cell_depth.size >= kCells && cell_flags.data && cell_flags.size >= kCells &&
         cell_parent.data && cell_parent.size >= kCells && cell_size.data &&
         cell_size.size >= kCells && candidates.data && candidates.size >= kMaxCandidates &&
         state && result && camera.focal_q16 > 0;
}

bool PersonJob::Run() const {
  if (!Validate()) return false;
  *result = PersonResult{};
  make_cells(*this);
  join_cells(*this);
  const uint32_t n = measure(*this);
  write_mask(*this, choose(*this, n));
  return true;
}

}  // namespace puppet::rt::tracker
