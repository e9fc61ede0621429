// One frame of training or test data for the tracker, whatever made it (the synthetic
// renderer, a real depth file labelled from its reference skeleton): the person's depth at
// the tracker's working size, a part per pixel, and the joints it was made or measured with.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "tracker/body_parts.h"

namespace puppet::trainer::tracker {

struct LabelledFrame {
  int width = 320, height = 240;
  // Row-major, row 0 the top. The person's depth in mm; 0 where the pixel is not the
  // person (background, floor, no reading): the tracker's foreground cut is already made.
  std::vector<std::uint16_t> depth_mm;
  // The part of each person pixel (kNoPart elsewhere).
  std::vector<std::uint8_t> part;
  Joints joints{};                      // camera space, mm
  std::array<double, 20> confidence{};  // 1 for synthetic joints; the reference's own for real
  std::string source;                   // "a01_s01_e01#12", "synthetic#381"
  int subject = -1;  // the person (real: the dataset's subject; synthetic: the body)
};

}  // namespace puppet::trainer::tracker

namespace puppet::trainer::tracker {

// The frame's mirror image, as if the person were their own reflection: columns reflected
// about the camera's centre, camera-space X negated, left and right joints and parts
// swapped. Training on both a frame and its mirror keeps the forest from learning a
// stance (which leg is nearer) as a cue to which side is which.
LabelledFrame mirrored(const LabelledFrame& frame, double center_x);

}  // namespace puppet::trainer::tracker
