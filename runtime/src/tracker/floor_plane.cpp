#include "tracker/floor_plane.h"

#include "fixed/scale.h"
#include "fixed/vec3.h"
#include "tracker/tracker_format.h"

namespace puppet::rt::tracker {
namespace {

constexpr uint32_t kFirstRow = kHeight / 2, kRowStep = 8, kRows = 15;
constexpr uint32_t kFirstCol = 2, kColStep = 5, kCols = 64;
static_assert(kRows * kCols == kFloorPoints, "the grid fills the scratch");
static_assert(kFirstRow + kRowStep * (kRows - 1) < kHeight, "the grid's rows are in the image");
static_assert(kFirstCol + kColStep * (kCols - 1) < kWidth, "the grid's columns too");

// Numerical Recipes' 32-bit linear congruential generator: modular, so defined everywhere.
struct Sequence {
  uint32_t state = 0x9E3779B9u;
  // An index below n (the high bits of the product: no division).
  uint32_t below(uint32_t n) {
    state = state * 1664525u + 1013904223u;
    return static_cast<uint32_t>((uint64_t{state} * n) >> 32);
  }
  // An index below n, the low ones likelier (below a uniform one): the points are gathered
  // from the bottom row up, and the floor is what the lowest rows see.
  uint32_t low(uint32_t n) { return below(below(n) + 1); }
};

uint32_t gather(const uint16_t* background, const Camera& camera, Vec3Mm* points) {
  uint32_t n = 0;
  for (uint32_t r = 0; r < kRows; ++r) {
    const uint32_t row = kFirstRow + (kRows - 1 - r) * kRowStep;  // from the bottom up
    for (uint32_t c = 0; c < kCols; ++c) {
      const uint32_t col = kFirstCol + c * kColStep;
      const uint16_t z = background[row * kWidth + col];
      if (z != 0) {
        points[n++] =
            surface_point(camera, static_cast<int32_t>(col), static_cast<int32_t>(row), z);
      }
    }
  }
  return n;
}

// n . p in q30 mm (exact: |n| <= 2^30 per component, |p| < 2^15).
int64_t dot_q30(const Vec3Q30& n, const Vec3Mm& p) {
  return int64_t{n.x} * p.x + int64_t{n.y} * p.y + int64_t{n.z} * p.z;
}

// The unit normal of the plane through a, b, c, pointing up; false when the three are in a
// line or the plane is steeper than 45 degrees from horizontal (a wall, not a floor).
bool upward_normal(const Vec3Mm& a, const Vec3Mm& b, const Vec3Mm& c, Vec3Q30* out) {
  const int64_t e1[3] = {int64_t{b.x} - a.x, int64_t{b.y} - a.y, int64_t{b.z} - a.z};
  const int64_t e2[3] = {int64_t{c.x} - a.x, int64_t{c.y} - a.y, int64_t{c.z} - a.z};
  const int64_t cross[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                            e1[0] * e2[1] - e1[1] * e2[0]};
  uint64_t largest = 0;
  for (int64_t v : cross) {
    const uint64_t m = v < 0 ? 0 - static_cast<uint64_t>(v) : static_cast<uint64_t>(v);
    if (m > largest) largest = m;
  }
  if (largest == 0) return false;
  int32_t scaled[3];
  scale_components(cross, 3, full_range_shift(largest), scaled);
  const UnitVec3 u = normalize_mm({scaled[0], scaled[1], scaled[2]});
  if (!u.valid) return false;
  Vec3Q30 n = u.v;
  if (n.y < 0) n = {-n.x, -n.y, -n.z};
  if (magnitude32(n.x) > magnitude32(n.y) || magnitude32(n.z) > magnitude32(n.y)) return false;
  *out = n;
  return true;
}

// How well the plane fits the points: each point within the band scores the band less its
// distance (mm), so a plane through the floor beats a tilted one that still has the floor
// inside its band (and a few points of the wall besides).
uint64_t fit_score(const Vec3Mm* points, uint32_t n, const Vec3Q30& normal, int64_t offset_q30,
                   uint32_t band_mm) {
  uint64_t score = 0;
  for (uint32_t i = 0; i < n; ++i) {
    const int64_t h = dot_q30(normal, points[i]) - offset_q30;
    const uint64_t distance = static_cast<uint64_t>(h < 0 ? -h : h) >> 30;  // |h| < 2^62
    if (distance < band_mm) score += band_mm - distance;
  }
  return score;
}

// The plane in image terms (floor_plane.h): n . P = z * (n_x (col 2^16 - cx) / f
// + n_y (cy - row 2^16) / f + n_z).
void image_terms(const Camera& camera, FloorPlane* p) {
  const uint32_t f = static_cast<uint32_t>(camera.focal_q16);
  p->per_col_q30 = divide_signed_rounded(int64_t{p->normal.x} * 65536, f);
  p->per_row_q30 = -int64_t{divide_signed_rounded(int64_t{p->normal.y} * 65536, f)};
  // cx / f and cy / f in q30 are at most 3.2 * 2^30: below 2^32, not 2^31.
  const int64_t cx = divide_rounded(uint64_t(camera.center_x_q16) << 30, f);
  const int64_t cy = divide_rounded(uint64_t(camera.center_y_q16) << 30, f);
  p->base_q30 = p->normal.z + shift_right_floor(int64_t{p->normal.y} * cy - p->normal.x * cx, 30);
}

}  // namespace

bool FloorFitJob::Validate() const {
  return background.data && background.size >= uint32_t{kWidth} * kHeight && points.data &&
         points.size >= kFloorPoints && plane && band_mm >= 1 && camera.focal_q16 > 0;
}

bool FloorFitJob::Run() const {
  if (!Validate()) return false;
  *plane = FloorPlane{};
  const uint32_t n = gather(background.data, camera, points.data);
  if (n < kFloorMinInliers) return true;
  const int64_t band_q30 = int64_t{band_mm} << 30;
  Sequence sequence;
  uint64_t best = 0;
  Vec3Q30 best_normal = {0, 0, 0};
  int64_t best_offset_q30 = 0;
  for (uint32_t t = 0; t < kFloorTries; ++t) {
    const Vec3Mm& a = points.data[sequence.low(n)];
    const Vec3Mm& b = points.data[sequence.low(n)];
    const Vec3Mm& c = points.data[sequence.low(n)];
    Vec3Q30 normal;
    if (!upward_normal(a, b, c, &normal)) continue;
    const int64_t offset_q30 = dot_q30(normal, a);
    if (offset_q30 > -(int64_t{kFloorMinHeightMm} << 30)) continue;  // not below the camera
    const uint64_t score = fit_score(points.data, n, normal, offset_q30, band_mm);
    if (score > best) {
      best = score;
      best_normal = normal;
      best_offset_q30 = offset_q30;
    }
  }
  // The inliers of the best plane; its offset from all of them, not the three drawn points.
  uint32_t inliers = 0;
  int64_t sum_mm = 0;
  for (uint32_t i = 0; i < n; ++i) {
    const int64_t h = dot_q30(best_normal, points.data[i]);
    if (best > 0 && h - best_offset_q30 <= band_q30 && best_offset_q30 - h <= band_q30) {
      ++inliers;
      sum_mm += shift_right_floor(h, 30);
    }
  }
  if (inliers < kFloorMinInliers || inliers < (n >> 3)) return true;  // an eighth of the points
  plane->valid = true;
  plane->normal = best_normal;
  plane->offset_mm = divide_signed_rounded(sum_mm, inliers);
  image_terms(camera, plane);
  return true;
}

}  // namespace puppet::rt::tracker
