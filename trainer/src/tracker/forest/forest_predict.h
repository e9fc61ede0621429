// The trainer's double-precision path through a forest: the person's pixels sampled on the
// grid the runtime uses, every tree walked with the runtime's split rule, the leaves' votes
// gathered per joint and their densest mode found by mean shift, in doubles. Evaluation
// before export and the check of an export against the runtime both use it.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "model/geometry.h"
#include "tracker/depth_camera.h"
#include "tracker/forest/forest.h"

namespace puppet::trainer::tracker {

struct PredictOptions {
  int sample_pixels = 2048;
  std::uint16_t far_mm = 10000;
  std::array<double, 20> bandwidth_mm{};  // 0: 80 mm
  int iterations = 8;
  int seeds = 4;           // the weighted mean and the heaviest votes
  bool pair_limbs = true;  // limb pairs by two modes of both sides' votes, sides by the chain
};

struct JointEstimate {
  formats::Vec3 position_mm;
  double confidence = 0;  // the share of the joint's vote weight near the mode
  bool voted = false;
};

struct ForestPrediction {
  std::array<JointEstimate, 20> joints{};
  int stride = 1;
  std::vector<std::uint32_t> sample_pixel;  // working-pixel indices
  std::vector<std::uint8_t> sample_part;
};

// The sampling grid's stride for a person of `person_pixels`: the smallest step whose grid
// holds at most `sample_pixels` of them (counted on `mask`, one byte per pixel, non-zero for
// the person).
int sampling_stride(const std::vector<std::uint8_t>& mask, int width, int height,
                    int sample_pixels);

// `depth_mm` is the person only (0 elsewhere), width x height.
ForestPrediction predict_forest(const ForestD& forest, const std::vector<std::uint16_t>& depth_mm,
                                int width, int height, const DepthCamera& camera,
                                const PredictOptions& options);

}  // namespace puppet::trainer::tracker
