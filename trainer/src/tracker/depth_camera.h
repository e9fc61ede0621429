// The depth camera the tracker works in: a Kinect v1's depth image at 320 x 240, pinhole
// intrinsics (the SDK's nominal focal length and centre unless a recipe says otherwise).
// Pixel (col, row) has its centre at (col, row); row 0 is the top. Camera space as the
// Kinect SDK defines it: +X toward the sensor's left, +Y up, +Z away from the sensor, mm.
// The same numbers go into the tracker file's settings (as q16), so training, rendering,
// labelling and the runtime project and back-project alike.
#pragma once

#include "model/geometry.h"

namespace puppet::trainer::tracker {

struct DepthCamera {
  int width = 320, height = 240;
  double focal_px = 285.63;  // tracker-notes.md: SDK nominal at 320 x 240
  double center_x = 160, center_y = 120;

  // Where a camera-space point lands in the image (not rounded); z must be > 0.
  double column_of(const formats::Vec3& p) const { return center_x + focal_px * p.x / p.z; }
  double row_of(const formats::Vec3& p) const { return center_y - focal_px * p.y / p.z; }
  // The camera-space point seen at (col, row) at depth z mm.
  formats::Vec3 point_at(double col, double row, double z_mm) const {
    return {(col - center_x) * z_mm / focal_px, (center_y - row) * z_mm / focal_px, z_mm};
  }
};

}  // namespace puppet::trainer::tracker
