#include "io/depth_image.h"

#include <cairo.h>

#include <memory>

#include "core/error.h"
#include "core/files.h"

namespace puppet::drivers::io {
namespace {

constexpr int kNearMm = 500;   // the sensor's working range, roughly (§6)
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

cairo_status_t write_to_file(void* closure, const unsigned char* data, unsigned int length) {
  auto* file = static_cast<formats::AtomicFile*>(closure);
  try {
    file->write(std::string_view(reinterpret_cast<const char*>(data), length));
  } catch (const std::exception&) {
    return CAIRO_STATUS_WRITE_ERROR;
  }
  return CAIRO_STATUS_SUCCESS;
}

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
  const auto where = formats::Location::whole(path);
  if (frame.width <= 0 || frame.height <= 0 ||
      frame.raw.size() != static_cast<std::size_t>(frame.width) * static_cast<std::size_t>(frame.height)) {
    throw formats::FormatError(where, "depth frame has no pixels");
  }
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, frame.width, frame.height),
      &cairo_surface_destroy);
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    throw formats::FormatError(where, "cannot create the image");
  }
  cairo_surface_flush(surface.get());
  unsigned char* pixels = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int y = 0; y < frame.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(pixels + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < frame.width; ++x) {
      const std::uint16_t raw = frame.raw[static_cast<std::size_t>(y * frame.width + x)];
      const auto c = depth_colour(to_mm.mm[raw & 0x7FF]);
      row[x] = 0xFF000000u | static_cast<std::uint32_t>(c[0]) << 16 |
               static_cast<std::uint32_t>(c[1]) << 8 | c[2];  // cairo RGB24: native xRGB
    }
  }
  cairo_surface_mark_dirty(surface.get());
  formats::AtomicFile file(path);
  if (cairo_surface_write_to_png_stream(surface.get(), &write_to_file, &file) !=
      CAIRO_STATUS_SUCCESS) {
    throw formats::FormatError(where, "cannot write the PNG");
  }
  file.commit();
}

}  // namespace puppet::drivers::io
