#include "tracker/synthetic/kinect_depth.h"

#include <algorithm>
#include <cmath>

namespace puppet::trainer::tracker::synthetic {
namespace {

constexpr double kRawSlope = -0.0030711016, kRawOffset = 3.3309495161;  // 1/m per raw, 1/m

std::size_t at(int width, int col, int row) {
  return static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
         static_cast<std::size_t>(col);
}

// No reading where the projector's pattern cannot reach. The projector sits `baseline` to
// the sensor's right (camera -X) of the IR camera, so a surface point seen at column c with
// depth z lies on the projector's ray p = c + f b / z (pixels). Along a row, a point whose p
// is below that of a point to its left lies behind that point as the projector sees it: in
// its shadow, which falls on the +X side (larger columns) of nearer things.
void cast_shadows(const DepthHits& hits, const DepthCamera& camera, double baseline_mm,
                  std::vector<bool>& dark) {
  const double fb = camera.focal_px * baseline_mm;
  constexpr double kTolerancePx = 0.1;
  const PixelWindow& w = hits.window;
  for (int row = w.row0; row < w.row0 + w.rows; ++row) {
    double reach = -1e30;  // the largest projector coordinate seen so far in the row
    for (int col = w.col0; col < w.col0 + w.cols; ++col) {
      const std::size_t i = at(hits.width, col, row);
      const double z = hits.depth_mm[i];
      if (z == kNoHit) continue;
      const double p = camera.center_x + camera.focal_px * hits.ray[w.index(col, row)].x + fb / z;
      if (p < reach - kTolerancePx) dark[i] = true;
      reach = std::max(reach, p);
    }
  }
}

// Whether a pixel's true depth differs from a 4-neighbour's by more than `jump` mm, or a
// neighbour shows nothing.
bool at_discontinuity(const DepthHits& hits, int col, int row, double jump) {
  const double z = hits.depth_mm[at(hits.width, col, row)];
  const int dc[4] = {1, -1, 0, 0}, dr[4] = {0, 0, 1, -1};
  for (int k = 0; k < 4; ++k) {
    const int c = col + dc[k], r = row + dr[k];
    if (c < 0 || r < 0 || c >= hits.width || r >= hits.height) continue;
    const double n = hits.depth_mm[at(hits.width, c, r)];
    if (n == kNoHit || std::fabs(n - z) > jump) return true;
  }
  return false;
}

// Whether the pixel at window position k is hit and has a 4-neighbour that is not, or
// lies more than `jump` farther.
bool nearer_side_of_edge(const std::vector<double>& z, const PixelWindow& w, int col, int row,
                         double jump) {
  const double here = z[w.index(col, row)];
  if (here == kNoHit) return false;
  const int dc[4] = {1, -1, 0, 0}, dr[4] = {0, 0, 1, -1};
  for (int k = 0; k < 4; ++k) {
    const int c = col + dc[k], r = row + dr[k];
    if (c < w.col0 || r < w.row0 || c >= w.col0 + w.cols || r >= w.row0 + w.rows) continue;
    if (z[w.index(c, r)] > here + jump) return true;  // a miss is kNoHit: farther than anything
  }
  return false;
}

}  // namespace

double millimetres_from_raw(double raw) {
  const double inverse_m = raw * kRawSlope + kRawOffset;
  return inverse_m > 0 ? 1000.0 / inverse_m : 0.0;
}

double raw_from_millimetres(double mm) {
  return (1000.0 / mm - kRawOffset) / kRawSlope;
}

double raw_step_mm(double mm) {
  return -kRawSlope * mm * mm / 1000.0;
}

double axial_sigma_mm(NoiseModel model, double mm) {
  if (model == NoiseModel::Nguyen) {
    const double from = mm / 1000.0 - 0.4;
    return 1.2 + 1.9 * from * from;
  }
  return 1.425e-6 * mm * mm;
}

std::vector<float> smooth_field(int width, int height, int cell, RandomStream& random) {
  std::vector<float> field(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  if (cell <= 1) {
    for (float& v : field) v = static_cast<float>(random.rough_normal());
    return field;
  }
  const int gw = width / cell + 2, gh = height / cell + 2;
  std::vector<double> grid(static_cast<std::size_t>(gw) * static_cast<std::size_t>(gh));
  for (double& g : grid) g = random.rough_normal();
  for (int row = 0; row < height; ++row) {
    const int gr = row / cell;
    const double fy = static_cast<double>(row % cell) / cell;
    for (int col = 0; col < width; ++col) {
      const int gc = col / cell;
      const double fx = static_cast<double>(col % cell) / cell;
      const double v00 = grid[at(gw, gc, gr)], v10 = grid[at(gw, gc + 1, gr)];
      const double v01 = grid[at(gw, gc, gr + 1)], v11 = grid[at(gw, gc + 1, gr + 1)];
      const double v = (1 - fy) * ((1 - fx) * v00 + fx * v10) + fy * ((1 - fx) * v01 + fx * v11);
      // The weights' squares sum to this: dividing by its root restores unit variance.
      const double w2 = ((1 - fx) * (1 - fx) + fx * fx) * ((1 - fy) * (1 - fy) + fy * fy);
      field[at(width, col, row)] = static_cast<float>(v / std::sqrt(w2));
    }
  }
  return field;
}

PixelJitter make_jitter(const PixelWindow& window, const SensorSettings& s, RandomStream& random) {
  PixelJitter j;
  if (s.jitter_px <= 0) return j;
  j.dx = smooth_field(window.cols, window.rows, s.jitter_cell_px, random);
  j.dy = smooth_field(window.cols, window.rows, s.jitter_cell_px, random);
  // The ray caster looks for a solid up to 2 pixels outside its box; keep the shifts inside.
  for (auto* field : {&j.dx, &j.dy}) {
    for (float& v : *field) v = std::clamp(static_cast<float>(v * s.jitter_px), -1.5f, 1.5f);
  }
  return j;
}

void bleed_edges(DepthHits& hits, const SensorSettings& s, RandomStream& random) {
  if (s.bleed_px <= 0) return;
  constexpr double kMost = 3;
  const PixelWindow& w = hits.window;
  std::vector<float> reach = smooth_field(w.cols, w.rows, s.bleed_cell_px, random);
  for (float& v : reach)
    v = static_cast<float>(std::clamp(s.bleed_px + s.bleed_spread_px * v, 0.0, kMost));
  // The depths and solids before any spreading, over the window.
  std::vector<double> z(w.size());
  std::vector<std::int16_t> solid(w.size());
  for (int row = w.row0; row < w.row0 + w.rows; ++row) {
    for (int col = w.col0; col < w.col0 + w.cols; ++col) {
      z[w.index(col, row)] = hits.depth_mm[at(hits.width, col, row)];
      solid[w.index(col, row)] = hits.solid[at(hits.width, col, row)];
    }
  }
  const int r = static_cast<int>(kMost);
  for (int row = w.row0; row < w.row0 + w.rows; ++row) {
    for (int col = w.col0; col < w.col0 + w.cols; ++col) {
      if (!nearer_side_of_edge(z, w, col, row, s.edge_jump_mm)) continue;
      const double near = z[w.index(col, row)];
      for (int rr = std::max(w.row0, row - r); rr <= std::min(w.row0 + w.rows - 1, row + r); ++rr) {
        for (int cc = std::max(w.col0, col - r); cc <= std::min(w.col0 + w.cols - 1, col + r);
             ++cc) {
          const std::size_t k = w.index(cc, rr);
          const double d2 = (cc - col) * (cc - col) + (rr - row) * (rr - row);
          if (z[k] <= near + s.edge_jump_mm || d2 > reach[k] * reach[k]) continue;
          const std::size_t i = at(hits.width, cc, rr);
          if (near < hits.depth_mm[i]) {
            hits.depth_mm[i] = near;
            hits.solid[i] = solid[w.index(col, row)];
          }
        }
      }
    }
  }
}

SensorImage measure(const DepthHits& hits, const DepthCamera& camera, const SensorSettings& s,
                    RandomStream& random) {
  const int w = hits.width, h = hits.height;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  SensorImage out;
  out.width = w;
  out.height = h;
  out.raw.assign(n, kNoReading);
  out.mm.assign(n, 0);

  std::vector<bool> dark(n, false);
  if (s.shadows) cast_shadows(hits, camera, s.baseline_mm, dark);

  const PixelWindow& window = hits.window;
  std::vector<float> smooth, white;
  const bool noisy = s.noise_scale > 0;
  if (noisy) {
    smooth = smooth_field(window.cols, window.rows, s.noise_cell_px, random);
    white = smooth_field(window.cols, window.rows, 1, random);
  }
  const double smooth_weight = std::sqrt(std::clamp(s.noise_smooth_share, 0.0, 1.0));
  const double white_weight = std::sqrt(1 - smooth_weight * smooth_weight);

  for (int row = window.row0; row < window.row0 + window.rows; ++row) {
    for (int col = window.col0; col < window.col0 + window.cols; ++col) {
      const std::size_t i = at(w, col, row);
      const double z = hits.depth_mm[i];
      if (z == kNoHit || dark[i] || z < s.min_mm || z > s.max_mm) continue;
      // Dropouts draw for every pixel at an edge, so the draws do not depend on the noise.
      if (s.edge_dropout > 0 && at_discontinuity(hits, col, row, s.edge_jump_mm) &&
          random.chance(s.edge_dropout)) {
        continue;
      }
      double raw = raw_from_millimetres(z);
      if (noisy) {
        const double sigma_raw = s.noise_scale * axial_sigma_mm(s.noise_model, z) / raw_step_mm(z);
        const std::size_t k = window.index(col, row);
        raw += sigma_raw * (smooth_weight * smooth[k] + white_weight * white[k]);
      }
      if (s.quantise) raw = std::nearbyint(raw);
      const double mm = millimetres_from_raw(raw);
      if (raw < 0 || raw >= kNoReading || mm <= 0 || mm >= 65535) continue;
      out.raw[i] = static_cast<std::uint16_t>(std::lround(raw));
      out.mm[i] = static_cast<std::uint16_t>(std::lround(mm));
    }
  }

  // Holes: discs of no reading.
  const int holes =
      s.holes_per_frame > 0 ? static_cast<int>(s.holes_per_frame * 2 * random.unit() + 0.5) : 0;
  for (int k = 0; k < holes; ++k) {
    // Centred on a pixel that has a reading (a few tries): a hole shows only there.
    double cc = 0, cr = 0;
    for (int attempt = 0; attempt < 64; ++attempt) {
      cc = window.col0 + random.uniform(0, window.cols);
      cr = window.row0 + random.uniform(0, window.rows);
      if (out.mm[at(w, static_cast<int>(cc), static_cast<int>(cr))] != 0) break;
    }
    const double radius = random.uniform(0.5, std::max(0.5, s.hole_radius_px));
    const int r = static_cast<int>(std::ceil(radius));
    for (int row = std::max(0, static_cast<int>(cr) - r);
         row <= std::min(h - 1, static_cast<int>(cr) + r); ++row) {
      for (int col = std::max(0, static_cast<int>(cc) - r);
           col <= std::min(w - 1, static_cast<int>(cc) + r); ++col) {
        const double dx = col + 0.5 - cc, dy = row + 0.5 - cr;
        if (dx * dx + dy * dy > radius * radius) continue;
        out.raw[at(w, col, row)] = kNoReading;
        out.mm[at(w, col, row)] = 0;
      }
    }
  }
  return out;
}

}  // namespace puppet::trainer::tracker::synthetic
