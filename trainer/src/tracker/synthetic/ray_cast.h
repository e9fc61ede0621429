// Ray casting solids into a depth image: per pixel the depth of the nearest hit and which
// solid it was. Each solid is tried only over the pixels its bounding box projects to, and
// only inside a window of the image (the box around everything cast, so a person-only
// frame does no work where nothing can be hit).
//
// A pixel's ray may be shifted by a fraction of a pixel (`jitter`): the Kinect's depth at a
// pixel comes from a correlation window, so where an edge falls shifts by about half a pixel
// from pixel to pixel (tracker-notes.md), which makes a real silhouette's edge ragged.
#pragma once

#include <cstdint>
#include <vector>

#include "tracker/depth_camera.h"
#include "tracker/synthetic/volume.h"

namespace puppet::trainer::tracker::synthetic {

// A rectangle of pixels; per-pixel fields over it are row-major, its own size.
struct PixelWindow {
  int col0 = 0, row0 = 0, cols = 0, rows = 0;
  std::size_t size() const {
    return static_cast<std::size_t>(cols) * static_cast<std::size_t>(rows);
  }
  std::size_t index(int col, int row) const {
    return static_cast<std::size_t>(row - row0) * static_cast<std::size_t>(cols) +
           static_cast<std::size_t>(col - col0);
  }
};

PixelWindow whole_image(const DepthCamera& camera);
// The pixels the solids' boxes project to, widened by `margin` and cut to the image.
PixelWindow window_of(const std::vector<Volume>& solids, const DepthCamera& camera, int margin);

struct DepthHits {
  int width = 0, height = 0;        // the image's
  PixelWindow window;               // where rays were cast; nothing is hit outside it
  std::vector<double> depth_mm;     // over the image: kNoHit where no solid is hit
  std::vector<std::int16_t> solid;  // over the image: the solid hit, -1 where none
  std::vector<formats::Vec3> ray;   // over the window: the ray (z = 1), jitter included
};

// Column and row shifts per pixel of `window`, in pixels (empty: none); at most 1.5.
struct PixelJitter {
  std::vector<float> dx, dy;
};

// An image of no hits with the rays of the window's pixels.
DepthHits empty_hits(const DepthCamera& camera, const PixelWindow& window,
                     const PixelJitter& jitter);

// Casts `solids` into `hits`, keeping the nearer of what is there and what they show; the
// solid indices written are `first_index` + the index in `solids`.
void cast_solids(const std::vector<Volume>& solids, const DepthCamera& camera, DepthHits& hits,
                 int first_index = 0);

}  // namespace puppet::trainer::tracker::synthetic
