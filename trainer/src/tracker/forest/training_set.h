// The forest's training set: each labelled frame's person cropped to its bounding box (a
// probe outside the box reads "far", as a probe off the person does, so nothing is lost),
// and a sample of its pixels, balanced over the body parts so that hands and feet weigh in
// beside the torso.
#pragma once

#include <cstdint>
#include <vector>

#include "tracker/body_parts.h"
#include "tracker/depth_camera.h"
#include "tracker/labelled_frame.h"
#include "tracker/random_stream.h"

namespace puppet::trainer::tracker {

struct CroppedDepth {
  int x0 = 0, y0 = 0, w = 0, h = 0;  // the box in the working image
  std::vector<std::uint16_t> depth;  // w * h, 0 where the pixel is not the person
  // The depth the split rule reads at working pixel (col, row): the person's depth, or `far`.
  std::uint16_t at(int col, int row, std::uint16_t far) const {
    const int c = col - x0, r = row - y0;
    if (c < 0 || r < 0 || c >= w || r >= h) return far;
    const std::uint16_t d = depth[static_cast<std::size_t>(r) * static_cast<std::size_t>(w) +
                                  static_cast<std::size_t>(c)];
    return d ? d : far;
  }
};

struct TrainingSample {
  std::uint32_t image = 0;
  std::int16_t col = 0, row = 0;
  std::uint16_t depth_mm = 0;
  std::uint8_t part = 0;
  std::int32_t scale_q16 = 0;     // probe_scale_q16 of its depth
  float point_mm[3] = {0, 0, 0};  // its surface point, camera space
};

struct SamplingOptions {
  int pixels_per_part = 40;    // at most this many of each part per frame ...
  int pixels_per_frame = 600;  // ... and this many in all
  std::uint16_t far_mm = 10000;
};

struct TrainingSet {
  std::vector<CroppedDepth> images;
  std::vector<Joints> joints;  // per image
  std::vector<int> subjects;   // per image
  // Per image, bit j: joint j lies inside the image, so its pixels may learn where it is
  // (a foot below the image's edge tells nothing about where the leg's end votes).
  std::vector<std::uint32_t> joints_in_view;
  std::vector<TrainingSample> samples;
  std::uint16_t far_mm = 10000;

  // The split feature of sample s for probes u, v (the runtime's rule).
  int feature(const TrainingSample& s, const std::int16_t u[2], const std::int16_t v[2]) const;
};

// Appends `frames` to the set, sampling each with its own stream, RandomStream::stream(seed,
// its index in the set), so the sample does not depend on how frames were batched.
void add_frames(TrainingSet& set, const std::vector<LabelledFrame>& frames,
                const DepthCamera& camera, const SamplingOptions& options, std::uint64_t seed);

}  // namespace puppet::trainer::tracker
