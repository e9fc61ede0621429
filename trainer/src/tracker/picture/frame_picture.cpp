#include "tracker/picture/frame_picture.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "model/joint_sets.h"

namespace puppet::trainer::tracker {
namespace {

using Rgb = std::array<std::uint8_t, 3>;
constexpr Rgb kBackground{22, 24, 30};
constexpr Rgb kBone{250, 250, 250};
constexpr Rgb kJoint{255, 220, 0};

struct Window {
  int col0 = 0, row0 = 0, cols = 0, rows = 0;
};

// The window of the frame a picture shows: the crop centred on the person's pixels, kept
// inside the frame.
Window window_of(const LabelledFrame& f, const PictureOptions& o) {
  if (o.crop_width <= 0 || o.crop_height <= 0) return {0, 0, f.width, f.height};
  int c0 = f.width, c1 = -1, r0 = f.height, r1 = -1;
  for (int row = 0; row < f.height; ++row) {
    for (int col = 0; col < f.width; ++col) {
      if (f.depth_mm[static_cast<std::size_t>(row) * static_cast<std::size_t>(f.width) +
                     static_cast<std::size_t>(col)] == 0) {
        continue;
      }
      c0 = std::min(c0, col), c1 = std::max(c1, col), r0 = std::min(r0, row),
      r1 = std::max(r1, row);
    }
  }
  const int cols = std::min(o.crop_width, f.width), rows = std::min(o.crop_height, f.height);
  const int cc = c1 < 0 ? f.width / 2 : (c0 + c1) / 2, rc = r1 < 0 ? f.height / 2 : (r0 + r1) / 2;
  return {std::clamp(cc - cols / 2, 0, f.width - cols),
          std::clamp(rc - rows / 2, 0, f.height - rows), cols, rows};
}

void put(formats::RgbImage& image, int x, int y, const Rgb& c) {
  if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
  std::uint8_t* p = image.rgb.data() + 3 * (static_cast<std::size_t>(y) * image.width + x);
  p[0] = c[0], p[1] = c[1], p[2] = c[2];
}

void line(formats::RgbImage& image, double x0, double y0, double x1, double y1, const Rgb& c) {
  const int steps =
      static_cast<int>(std::ceil(std::max(std::fabs(x1 - x0), std::fabs(y1 - y0)))) + 1;
  for (int s = 0; s <= steps; ++s) {
    const double t = static_cast<double>(s) / steps;
    put(image, static_cast<int>(std::lround(x0 + (x1 - x0) * t)),
        static_cast<int>(std::lround(y0 + (y1 - y0) * t)), c);
  }
}

void disc(formats::RgbImage& image, double x, double y, double r, const Rgb& c, bool hollow) {
  const int reach = static_cast<int>(std::ceil(r));
  for (int dy = -reach; dy <= reach; ++dy) {
    for (int dx = -reach; dx <= reach; ++dx) {
      const double d2 = dx * dx + dy * dy;
      if (d2 > r * r || (hollow && d2 < (r - 1.2) * (r - 1.2))) continue;
      put(image, static_cast<int>(std::lround(x)) + dx, static_cast<int>(std::lround(y)) + dy, c);
    }
  }
}

// One panel of the frame's window at `left` in the picture.
void draw_panel(const LabelledFrame& f, const DepthCamera& camera, const Window& w,
                const PictureOptions& o, bool parts, int left, formats::RgbImage& image) {
  std::uint16_t near = 65535, far = 0;
  for (std::uint16_t z : f.depth_mm) {
    if (z) near = std::min(near, z), far = std::max(far, z);
  }
  const double span = std::max(1.0, static_cast<double>(far) - near);
  for (int row = 0; row < w.rows; ++row) {
    for (int col = 0; col < w.cols; ++col) {
      const std::size_t i =
          static_cast<std::size_t>(row + w.row0) * static_cast<std::size_t>(f.width) +
          static_cast<std::size_t>(col + w.col0);
      Rgb c = kBackground;
      if (f.depth_mm[i]) {
        const double light = 1 - 0.65 * (f.depth_mm[i] - near) / span;
        const Rgb base = parts ? part_colour(f.part[i]) : Rgb{255, 255, 255};
        const double gain = parts ? 0.35 + 0.65 * light : light;
        for (int k = 0; k < 3; ++k) c[k] = static_cast<std::uint8_t>(std::lround(base[k] * gain));
      }
      for (int dy = 0; dy < o.scale; ++dy) {
        for (int dx = 0; dx < o.scale; ++dx)
          put(image, left + col * o.scale + dx, row * o.scale + dy, c);
      }
    }
  }
  if (!o.skeleton) return;
  std::array<double, 20> x{}, y{};
  std::array<bool, 20> seen{};
  for (std::size_t j = 0; j < 20; ++j) {
    seen[j] = f.joints[j].z > 1;
    if (!seen[j]) continue;
    x[j] = left + (camera.column_of(f.joints[j]) - w.col0 + 0.5) * o.scale;
    y[j] = (camera.row_of(f.joints[j]) - w.row0 + 0.5) * o.scale;
  }
  const auto& parents = formats::kinect_v1().parents;
  for (std::size_t j = 1; j < 20; ++j) {
    const auto p = static_cast<std::size_t>(parents[j]);
    if (seen[j] && seen[p]) line(image, x[p], y[p], x[j], y[j], kBone);
  }
  for (std::size_t j = 0; j < 20; ++j) {
    if (seen[j]) disc(image, x[j], y[j], 1.0 + o.scale, kJoint, f.confidence[j] < 0.5);
  }
}

}  // namespace

formats::RgbImage frame_picture(const LabelledFrame& frame, const DepthCamera& camera,
                                const PictureOptions& options) {
  PictureOptions o = options;
  o.scale = std::clamp(o.scale, 1, 8);
  const Window w = window_of(frame, o);
  const int panels = o.style == PictureStyle::DepthAndParts ? 2 : 1;
  const int panel_width = w.cols * o.scale;
  formats::RgbImage image(panel_width * panels + (panels - 1) * o.scale, w.rows * o.scale);
  for (std::size_t i = 0; i < image.rgb.size(); i += 3) {
    std::copy(kBackground.begin(), kBackground.end(),
              image.rgb.begin() + static_cast<std::ptrdiff_t>(i));
  }
  if (o.style != PictureStyle::Parts) draw_panel(frame, camera, w, o, false, 0, image);
  if (o.style != PictureStyle::Depth) {
    draw_panel(frame, camera, w, o, true, (panels - 1) * (panel_width + o.scale), image);
  }
  return image;
}

formats::RgbImage picture_sheet(const std::vector<formats::RgbImage>& pictures, int columns,
                                int gap) {
  columns = std::max(1, columns);
  int cell_w = 1, cell_h = 1;
  for (const auto& p : pictures)
    cell_w = std::max(cell_w, p.width), cell_h = std::max(cell_h, p.height);
  const int n = static_cast<int>(pictures.size());
  const int cols = std::max(1, std::min(columns, n)),
            rows = std::max(1, (n + columns - 1) / columns);
  formats::RgbImage sheet(cols * cell_w + (cols + 1) * gap, rows * cell_h + (rows + 1) * gap);
  std::fill(sheet.rgb.begin(), sheet.rgb.end(), std::uint8_t{8});
  for (int k = 0; k < n; ++k) {
    const formats::RgbImage& p = pictures[static_cast<std::size_t>(k)];
    const int x0 = gap + (k % columns) * (cell_w + gap), y0 = gap + (k / columns) * (cell_h + gap);
    for (int y = 0; y < p.height; ++y) {
      std::copy_n(p.pixel(0, y), 3 * static_cast<std::size_t>(p.width),
                  sheet.rgb.data() + 3 * (static_cast<std::size_t>(y0 + y) * sheet.width + x0));
    }
  }
  return sheet;
}

void write_frame_picture(const std::string& path, const LabelledFrame& frame,
                         const DepthCamera& camera, const PictureOptions& options) {
  formats::write_png(path, frame_picture(frame, camera, options));
}

}  // namespace puppet::trainer::tracker
