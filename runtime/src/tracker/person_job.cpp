#include "tracker/person_job.h"

#include "fixed/reciprocal.h"
#include "tracker/mask.h"
#include "tracker/tracker_format.h"

namespace puppet::rt::tracker {
namespace {

constexpr uint16_t kNoCandidate = 0xFFFF;

uint32_t difference(uint32_t a, uint32_t b) {
  return a > b ? a - b : b - a;
}

// The job's arrays as plain pointers held in locals: byte stores (mask, cell flags) may
// alias anything, and through the job's spans they would make every pointer reload.
struct Arrays {
  const uint16_t* depth;
  uint8_t* mask;
  uint16_t* person_depth;
  const uint16_t* cell_depth;
  const uint8_t* cell_flags;
  uint16_t* parent;
  uint16_t* size;
  uint32_t join;
};

Arrays arrays_of(const PersonJob& j) {
  return {j.depth.data,      j.mask.data,        j.person_depth.data, j.cell_depth.data,
          j.cell_flags.data, j.cell_parent.data, j.cell_size.data,    j.join_depth_mm};
}

bool foreground_cell(const Arrays& a, uint32_t c) {
  return (a.cell_flags[c] & kCellCountMask) != 0;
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

bool joins(const Arrays& a, uint32_t c, uint32_t other) {
  return foreground_cell(a, other) && difference(a.cell_depth[c], a.cell_depth[other]) <= a.join;
}

// Cell c (not yet in any piece) joined to the pieces of its left and upper neighbours where
// they join it: its root the smaller of theirs, the larger root under the smaller one.
void join_cell(const Arrays& a, uint32_t c, bool left, bool up) {
  uint32_t root = left ? find(a.parent, c - 1) : c;
  if (up) {
    const uint32_t other = find(a.parent, c - kCellCols);
    if (root == c || other < root) {
      if (root != c) a.parent[root] = static_cast<uint16_t>(other);
      root = other;
    } else if (root < other) {
      a.parent[other] = static_cast<uint16_t>(root);
    }
  }
  a.parent[c] = static_cast<uint16_t>(root);
}

void join_cells(const Arrays& a, const CellBox& box) {
  for (uint32_t cr = box.row_min; cr <= box.row_max; ++cr) {
    for (uint32_t cc = box.col_min; cc <= box.col_max; ++cc) {
      const uint32_t c = cr * kCellCols + cc;
      a.size[c] = 0;
      if (!foreground_cell(a, c)) continue;
      join_cell(a, c, cc > 0 && joins(a, c, c - 1), cr > 0 && joins(a, c, c - kCellCols));
    }
  }
  for (uint32_t cr = box.row_min; cr <= box.row_max; ++cr) {
    for (uint32_t cc = box.col_min; cc <= box.col_max; ++cc) {
      const uint32_t c = cr * kCellCols + cc;
      if (!foreground_cell(a, c)) continue;
      const uint32_t root = a.parent[a.parent[c]];
      a.parent[c] = static_cast<uint16_t>(root);
      const uint32_t size = a.size[root] + (a.cell_flags[c] & kCellCountMask);
      a.size[root] = static_cast<uint16_t>(size > 0xFFFF ? 0xFFFF : size);
    }
  }
}

// The candidates, measured; each root's cell_size becomes its candidate index (or none).
uint32_t measure(const PersonJob& j, const Arrays& a, const CellBox& box) {
  uint32_t n = 0;
  for (uint32_t cr = box.row_min; cr <= box.row_max; ++cr) {
    for (uint32_t cc = box.col_min; cc <= box.col_max; ++cc) {
      const uint32_t c = cr * kCellCols + cc;
      if (!foreground_cell(a, c) || a.parent[c] != c) continue;
      const uint16_t pixels = a.size[c];
      a.size[c] = kNoCandidate;
      if (pixels < j.min_person_pixels || n == kMaxCandidates) continue;
      j.candidates[n] = {static_cast<uint16_t>(c), pixels, 0, 0, 0, 0, 0};
      a.size[c] = static_cast<uint16_t>(n++);
    }
  }
  for (uint32_t cr = box.row_min; cr <= box.row_max; ++cr) {
    for (uint32_t cc = box.col_min; cc <= box.col_max; ++cc) {
      const uint32_t c = cr * kCellCols + cc;
      if (!foreground_cell(a, c)) continue;
      const uint16_t id = a.size[a.parent[c]];
      if (id == kNoCandidate) continue;
      Candidate& k = j.candidates[id];
      ++k.cells;
      if (a.cell_flags[c] & kCellWasPerson) ++k.overlap;
      k.sum_col += cc;
      k.sum_row += cr;
      k.sum_depth += a.cell_depth[c];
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

// The bounds of the person's pixels as write_mask finds them, a cell at a time: `inside` bit
// k set when pixel k of cell (cc, cr) is the person's (k = 0, 1 the top row, 2, 3 the bottom;
// k & 1 the right column).
struct Bounds {
  uint32_t pixels = 0, col_min = kWidth, col_max = 0, row_min = kHeight, row_max = 0;
  void add(uint32_t cc, uint32_t cr, uint32_t inside) {
    static constexpr uint8_t kCount[16] = {0, 1, 1, 2, 1, 2, 2, 3, 1, 2, 2, 3, 2, 3, 3, 4};
    pixels += kCount[inside];
    const uint32_t left = 2 * cc + ((inside & 0x5u) ? 0 : 1),
                   right = 2 * cc + ((inside & 0xAu) ? 1 : 0);
    const uint32_t top = 2 * cr + ((inside & 0x3u) ? 0 : 1),
                   bottom = 2 * cr + ((inside & 0xCu) ? 1 : 0);
    col_min = left < col_min ? left : col_min;
    col_max = right > col_max ? right : col_max;
    row_min = top < row_min ? top : row_min;
    row_max = bottom > row_max ? bottom : row_max;
  }
};

// Cell by cell: a cell without foreground (most of the image) is a few stores; a cell with
// some, pixel by pixel.
void write_mask(const PersonJob& j, const Arrays& a, const CellBox& box, int32_t chosen) {
  const uint32_t root = chosen >= 0 ? j.candidates[static_cast<uint32_t>(chosen)].root : kCells;
  const uint16_t far = j.probe_far_mm;
  Bounds b;
  for (uint32_t cr = box.row_min; cr <= box.row_max; ++cr) {
    for (uint32_t cc = box.col_min; cc <= box.col_max; ++cc) {
      const uint32_t c = cr * kCellCols + cc;
      const uint32_t top = 2 * cr * kWidth + 2 * cc;
      if (!foreground_cell(a, c)) {
        // Adjacent stores of one type: the compiler merges them.
        a.mask[top] = a.mask[top + 1] = a.mask[top + kWidth] = a.mask[top + kWidth + 1] = 0;
        a.person_depth[top] = a.person_depth[top + 1] = far;
        a.person_depth[top + kWidth] = a.person_depth[top + kWidth + 1] = far;
        continue;
      }
      const bool person_cell = a.parent[c] == root;
      uint32_t inside = 0;
      for (uint32_t k = 0; k < 4; ++k) {
        const uint32_t p = top + (k >> 1) * kWidth + (k & 1);
        const uint32_t z = a.depth[p];
        uint8_t m = kMaskNone;
        uint16_t person = far;
        if (a.mask[p] & kMaskForeground) {
          m = kMaskForeground;
          if (person_cell && difference(z, a.cell_depth[c]) <= a.join) {
            m = kMaskPerson;
            person = static_cast<uint16_t>(z);
            inside |= 1u << k;
          }
        }
        a.mask[p] = m;
        a.person_depth[p] = person;
      }
      if (inside) b.add(cc, cr, inside);
    }
  }
  PersonResult& r = *j.result;
  r.pixels = b.pixels;
  if (b.pixels == 0) return;
  r.col_min = static_cast<uint16_t>(b.col_min);
  r.col_max = static_cast<uint16_t>(b.col_max);
  r.row_min = static_cast<uint16_t>(b.row_min);
  r.row_max = static_cast<uint16_t>(b.row_max);
}

}  // namespace

bool PersonJob::Validate() const {
  constexpr uint32_t kPixels = uint32_t{kWidth} * kHeight;
  return depth.data && depth.size >= kPixels && mask.data && mask.size >= kPixels &&
         person_depth.data && person_depth.size >= kPixels && cell_depth.data &&
         cell_depth.size >= kCells && cell_flags.data && cell_flags.size >= kCells &&
         cell_parent.data && cell_parent.size >= kCells && cell_size.data &&
         cell_size.size >= kCells && candidates.data && candidates.size >= kMaxCandidates && box &&
         box->col_max < kCellCols && box->row_max < kCellRows && state && result &&
         camera.focal_q16 > 0;
}

bool PersonJob::Run() const {
  if (!Validate()) return false;
  *result = PersonResult{};
  const Arrays a = arrays_of(*this);
  join_cells(a, *box);
  const uint32_t n = measure(*this, a, *box);
  write_mask(*this, a, *box, choose(*this, n));
  return true;
}

}  // namespace puppet::rt::tracker
