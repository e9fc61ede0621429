#include "tracker/eval/eval_picture.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "model/joint_sets.h"
#include "puppet/tracker.h"
#include "tracker/body_parts.h"
#include "tracker/depth_camera.h"

namespace puppet::trainer::tracker {
namespace {

constexpr int kScale = 2;
using Rgb = std::array<std::uint8_t, 3>;

void put(formats::RgbImage& im, int x, int y, const Rgb& c) {
  if (x < 0 || y < 0 || x >= im.width || y >= im.height) return;
  std::uint8_t* p = im.rgb.data() + 3 * (static_cast<std::size_t>(y) * im.width + x);
  p[0] = c[0], p[1] = c[1], p[2] = c[2];
}

void line(formats::RgbImage& im, double x0, double y0, double x1, double y1, const Rgb& c) {
  const int steps =
      static_cast<int>(std::ceil(std::max(std::fabs(x1 - x0), std::fabs(y1 - y0)))) + 1;
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const int x = static_cast<int>(std::lround(x0 + (x1 - x0) * t));
    const int y = static_cast<int>(std::lround(y0 + (y1 - y0) * t));
    for (int dy = 0; dy < 2; ++dy) {
      for (int dx = 0; dx < 2; ++dx) put(im, x + dx, y + dy, c);
    }
  }
}

void skeleton(formats::RgbImage& im, const std::array<formats::Vec3, 20>& joints,
              const std::array<Rgb, 20>& colours) {
  const DepthCamera camera;
  const formats::JointSet& set = formats::kinect_v1();
  for (std::size_t j = 0; j < 20; ++j) {
    const int parent = set.parents[j];
    if (parent < 0) continue;
    const formats::Vec3& a = joints[j];
    const formats::Vec3& b = joints[static_cast<std::size_t>(parent)];
    if (a.z <= 0 || b.z <= 0) continue;
    line(im, kScale * camera.column_of(a), kScale * camera.row_of(a), kScale * camera.column_of(b),
         kScale * camera.row_of(b), colours[j]);
  }
}

Rgb state_colour(std::uint8_t tracking) {
  if (tracking == PUPPET_TRACKED) return {40, 230, 40};
  if (tracking == PUPPET_INFERRED) return {240, 220, 0};
  return {230, 30, 30};
}

}  // namespace

formats::RgbImage eval_picture(const EvalPicture& f) {
  const int w = PUPPET_TRACKER_WIDTH, h = PUPPET_TRACKER_HEIGHT;
  formats::RgbImage im(w * kScale, h * kScale);
  std::uint16_t lo = 65535, hi = 0;
  for (std::uint16_t d : f.depth_mm) {
    if (d) lo = std::min(lo, d), hi = std::max(hi, d);
  }
  for (int y = 0; y < h * kScale; ++y) {
    for (int x = 0; x < w * kScale; ++x) {
      const std::uint16_t d = f.depth_mm[static_cast<std::size_t>((y / kScale) * w + x / kScale)];
      if (!d) continue;
      const auto g = static_cast<std::uint8_t>(160 - 110 * (d - lo) / std::max(1, hi - lo));
      put(im, x, y, {g, g, g});
    }
  }
  const int block = std::max<int>(1, f.stride) * kScale;
  for (std::size_t k = 0; k < f.sample_pixel.size(); ++k) {
    const int col = static_cast<int>(f.sample_pixel[k] % w),
              row = static_cast<int>(f.sample_pixel[k] / w);
    const Rgb c = part_colour(f.sample_part[k]);
    for (int dy = 0; dy < block; ++dy) {
      for (int dx = 0; dx < block; ++dx) {
        if (f.depth_mm[static_cast<std::size_t>(std::min(h - 1, row + dy / kScale) * w +
                                                std::min(w - 1, col + dx / kScale))]) {
          put(im, col * kScale + dx, row * kScale + dy, c);
        }
      }
    }
  }
  std::array<Rgb, 20> white;
  white.fill({255, 255, 255});
  skeleton(im, f.reference, white);
  std::array<Rgb, 20> states;
  for (std::size_t j = 0; j < 20; ++j) states[j] = state_colour(f.tracking[j]);
  skeleton(im, f.tracked, states);
  return im;
}

void write_eval_pictures(const std::string& dir, const std::string& stem,
                         const std::vector<EvalPicture>& pictures) {
  for (const EvalPicture& p : pictures) {
    const std::string frame = p.name.substr(p.name.find('#') + 1);
    formats::write_png((std::filesystem::path(dir) / (stem + "-" + frame + ".png")).string(),
                       eval_picture(p));
  }
}

}  // namespace puppet::trainer::tracker
