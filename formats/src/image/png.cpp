#include "image/png.h"

#include <cairo.h>

#include <algorithm>
#include <memory>
#include <string_view>

#include "core/error.h"
#include "core/files.h"

namespace puppet::formats {
namespace {

using Surface = std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)>;

cairo_status_t write_to_file(void* closure, const unsigned char* data, unsigned int length) {
  auto* file = static_cast<AtomicFile*>(closure);
  try {
    file->write(std::string_view(reinterpret_cast<const char*>(data), length));
  } catch (const std::exception&) {
    return CAIRO_STATUS_WRITE_ERROR;
  }
  return CAIRO_STATUS_SUCCESS;
}

struct ReadState {
  std::string_view bytes;
  std::size_t at = 0;
};

cairo_status_t read_from_memory(void* closure, unsigned char* data, unsigned int length) {
  auto* state = static_cast<ReadState*>(closure);
  if (state->bytes.size() - state->at < length) return CAIRO_STATUS_READ_ERROR;
  std::copy_n(state->bytes.data() + state->at, length, data);
  state->at += length;
  return CAIRO_STATUS_SUCCESS;
}

}  // namespace

void write_png(const std::string& path, const RgbImage& image) {
  const auto where = Location::whole(path);
  if (image.width <= 0 || image.height <= 0 ||
      image.rgb.size() != 3 * static_cast<std::size_t>(image.width) * image.height) {
    throw FormatError(where, "the image has no pixels or does not match its size");
  }
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, image.width, image.height),
                  &cairo_surface_destroy);
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    throw FormatError(where, "cannot create a " + std::to_string(image.width) + " x " +
                                 std::to_string(image.height) + " image");
  }
  cairo_surface_flush(surface.get());
  unsigned char* pixels = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int y = 0; y < image.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(pixels + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.pixel(x, y);
      row[x] = 0xFF000000u | static_cast<std::uint32_t>(p[0]) << 16 |
               static_cast<std::uint32_t>(p[1]) << 8 | p[2];  // cairo RGB24: native xRGB
    }
  }
  cairo_surface_mark_dirty(surface.get());
  AtomicFile file(path);
  if (cairo_surface_write_to_png_stream(surface.get(), &write_to_file, &file) !=
      CAIRO_STATUS_SUCCESS) {
    throw FormatError(where, "cannot write the PNG");
  }
  file.commit();
}

RgbImage read_png(const std::string& path) {
  const std::string bytes = read_file(path);
  ReadState state{bytes};
  Surface surface(cairo_image_surface_create_from_png_stream(&read_from_memory, &state),
                  &cairo_surface_destroy);
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    throw FormatError(Location::whole(path),
                      std::string("not a readable PNG: ") +
                          cairo_status_to_string(cairo_surface_status(surface.get())));
  }
  const cairo_format_t format = cairo_image_surface_get_format(surface.get());
  RgbImage image(cairo_image_surface_get_width(surface.get()),
                 cairo_image_surface_get_height(surface.get()));
  cairo_surface_flush(surface.get());
  const unsigned char* pixels = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int y = 0; y < image.height; ++y) {
    const unsigned char* row = pixels + static_cast<std::ptrdiff_t>(y) * stride;
    for (int x = 0; x < image.width; ++x) {
      std::uint8_t* out = image.rgb.data() + 3 * (static_cast<std::size_t>(y) * image.width + x);
      if (format == CAIRO_FORMAT_A8) {
        out[0] = out[1] = out[2] = row[x];
        continue;
      }
      // ARGB32 is premultiplied, so over black it is the colour bytes as they are.
      const std::uint32_t v = reinterpret_cast<const std::uint32_t*>(row)[x];
      out[0] = static_cast<std::uint8_t>(v >> 16);
      out[1] = static_cast<std::uint8_t>(v >> 8);
      out[2] = static_cast<std::uint8_t>(v);
    }
  }
  return image;
}

}  // namespace puppet::formats
