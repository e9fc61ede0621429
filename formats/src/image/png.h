// PNG images, the one reader and one writer of the format: 8-bit RGB pixels in memory,
// encoded and decoded by cairo (Debian's libcairo2). The depth snapshot (puppet-run kinect
// snapshot) and the motion sheet (puppet-train render) write through here; the tests read
// their pictures back through here.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace puppet::formats {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;  // row-major, 3 bytes per pixel (r, g, b)

  RgbImage() = default;
  RgbImage(int w, int h) : width(w), height(h), rgb(3 * static_cast<std::size_t>(w) * h) {}
  const std::uint8_t* pixel(int x, int y) const {
    return rgb.data() + 3 * (static_cast<std::size_t>(y) * width + x);
  }
};

// Writes atomically (core/files.h); throws FormatError naming the path when the image has no
// pixels or does not match its size, or the file cannot be written.
void write_png(const std::string& path, const RgbImage& image);

// Reads any PNG cairo reads (alpha is composed over black); throws FormatError naming the
// path when it cannot be read or is not a PNG.
RgbImage read_png(const std::string& path);

}  // namespace puppet::formats
