#include "tracker/synthetic/ray_cast.h"

#include <algorithm>
#include <cmath>

namespace puppet::trainer::tracker::synthetic {
namespace {

using formats::Vec3;

// Jittered rays may see a solid up to 1.5 pixels outside its projected box.
constexpr int kJitterMargin = 2;

// The pixels the box projects to (inclusive corners), widened by `margin`, cut to the image;
// empty (col1 < col0) when the box lies behind the sensor.
PixelWindow pixels_of(const Volume& v, const DepthCamera& camera, int margin) {
  if (v.high.z <= 1) return {};
  if (v.low.z <= 1) return whole_image(camera);  // around the sensor: any pixel may see it
  double c0 = 1e30, c1 = -1e30, r0 = 1e30, r1 = -1e30;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p{corner & 1 ? v.high.x : v.low.x, corner & 2 ? v.high.y : v.low.y,
                 corner & 4 ? v.high.z : v.low.z};
    const double c = camera.column_of(p), r = camera.row_of(p);
    c0 = std::min(c0, c), c1 = std::max(c1, c), r0 = std::min(r0, r), r1 = std::max(r1, r);
  }
  const auto cut = [](double x, int size) {
    return static_cast<int>(std::clamp(x, -1e6, static_cast<double>(size) + 1e6));
  };
  const int col0 = std::max(0, cut(std::floor(c0), camera.width) - margin);
  const int col1 = std::min(camera.width - 1, cut(std::ceil(c1), camera.width) + margin);
  const int row0 = std::max(0, cut(std::floor(r0), camera.height) - margin);
  const int row1 = std::min(camera.height - 1, cut(std::ceil(r1), camera.height) + margin);
  if (col1 < col0 || row1 < row0) return {};
  return {col0, row0, col1 - col0 + 1, row1 - row0 + 1};
}

}  // namespace

PixelWindow whole_image(const DepthCamera& camera) {
  return {0, 0, camera.width, camera.height};
}

PixelWindow window_of(const std::vector<Volume>& solids, const DepthCamera& camera, int margin) {
  int col0 = camera.width, row0 = camera.height, col1 = -1, row1 = -1;
  for (const Volume& v : solids) {
    const PixelWindow w = pixels_of(v, camera, margin);
    if (w.cols <= 0 || w.rows <= 0) continue;
    col0 = std::min(col0, w.col0), row0 = std::min(row0, w.row0);
    col1 = std::max(col1, w.col0 + w.cols - 1), row1 = std::max(row1, w.row0 + w.rows - 1);
  }
  if (col1 < col0) return {};
  return {col0, row0, col1 - col0 + 1, row1 - row0 + 1};
}

DepthHits empty_hits(const DepthCamera& camera, const PixelWindow& window,
                     const PixelJitter& jitter) {
  DepthHits h;
  h.width = camera.width;
  h.height = camera.height;
  h.window = window;
  const std::size_t n =
      static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height);
  h.depth_mm.assign(n, kNoHit);
  h.solid.assign(n, -1);
  h.ray.resize(window.size());
  const bool shifted = jitter.dx.size() == window.size() && jitter.dy.size() == window.size();
  for (int row = window.row0; row < window.row0 + window.rows; ++row) {
    for (int col = window.col0; col < window.col0 + window.cols; ++col) {
      const std::size_t i = window.index(col, row);
      h.ray[i] = camera.point_at(col + (shifted ? jitter.dx[i] : 0.0),
                                 row + (shifted ? jitter.dy[i] : 0.0), 1.0);
    }
  }
  return h;
}

void cast_solids(const std::vector<Volume>& solids, const DepthCamera& camera, DepthHits& hits,
                 int first_index) {
  const PixelWindow& w = hits.window;
  for (std::size_t s = 0; s < solids.size(); ++s) {
    const Volume& v = solids[s];
    const PixelWindow box = pixels_of(v, camera, kJitterMargin);
    const int col0 = std::max(box.col0, w.col0),
              col1 = std::min(box.col0 + box.cols, w.col0 + w.cols);
    const int row0 = std::max(box.row0, w.row0),
              row1 = std::min(box.row0 + box.rows, w.row0 + w.rows);
    for (int row = row0; row < row1; ++row) {
      for (int col = col0; col < col1; ++col) {
        const std::size_t i = static_cast<std::size_t>(row) * static_cast<std::size_t>(hits.width) +
                              static_cast<std::size_t>(col);
        const double t = first_hit(v, hits.ray[w.index(col, row)]);
        if (t < hits.depth_mm[i]) {
          hits.depth_mm[i] = t;
          hits.solid[i] = static_cast<std::int16_t>(first_index + static_cast<int>(s));
        }
      }
    }
  }
}

}  // namespace puppet::trainer::tracker::synthetic
