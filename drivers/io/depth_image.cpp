#include "io/depth_image.h"

#include <algorithm>

#include "core/error.h"
#include "image/png.h"

namespace puppet::drivers::io {
namespace {

constexpr int kNearMm = 500;  // the sensor's working range, roughly (§6)
constexpr int kFarMm = 4500;

struct Stop {
  double at;
  std::uint8_t r, g, b;
};
// A ramp that stays readable in grey-scale print too: lightness falls with distance.
constexpr Stop kRamp[] = {
    {0.00, 255, 255, 160}, {0.20, 255, 200, 40}, {0.40, 240, 90, 30},
    {0.60, 170, 40, 120},  {0.80, 70, 40, 170},  {1.00, 20, 20, 80},
};

}  // namespace

std::array<std::uint8_t, 3> depth_colour(std::uint16_t mm) {
  if (mm == 0) return {0, 0, 0};
  double t = (static_cast<double>(mm) - kNearMm) / (kFarMm - kNearMm);
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  std::size_t i = 0;
  while (i + 2 < sizeof kRamp / sizeof kRamp[0] && t > kRamp[i + 1].at) ++i;
  const Stop& a = kRamp[i];
  const Stop& b = kRamp[i + 1];
  const double u = (t - a.at) / (b.at - a.at);
  auto mix = [u](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(x + (y - x) * u + 0.5);
  };
  return {mix(a.r, b.r), mix(a.g, b.g), mix(a.b, b.b)};
}

void write_depth_png(const DepthFrame& frame, const kinect::DepthToMm& to_mm,
                     const std::string& path) {
  if (frame.width <= 0 || frame.height <= 0 ||
      frame.raw.size() !=
          static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height)) {
    throw formats::FormatError(formats::Location::whole(path), "depth frame has no pixels");
  }
  formats::RgbImage image(frame.width, frame.height);
  for (std::size_t i = 0; i < frame.raw.size(); ++i) {
    const auto c = depth_colour(to_mm.mm[frame.raw[i] & 0x7FF]);
    std::copy(c.begin(), c.end(), image.rgb.begin() + static_cast<std::ptrdiff_t>(3 * i));
  }
  formats::write_png(path, image);
}

}  // namespace puppet::drivers::io
