// A depth frame as a picture a person can look at: millimetres through a colour ramp
// (near = red/yellow, far = blue), no reading = black, written as PNG (formats image/png.h).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "io/depth_frame.h"
#include "kinect/depth_to_mm.h"

namespace puppet::drivers::io {

// Colour of one depth: 0 = no reading (black); 500..4500 mm spans the ramp (clamped).
std::array<std::uint8_t, 3> depth_colour(std::uint16_t mm);

// Writes the PNG atomically (core/files.h); throws formats::FormatError.
void write_depth_png(const DepthFrame& frame, const kinect::DepthToMm& to_mm,
                     const std::string& path);

}  // namespace puppet::drivers::io
