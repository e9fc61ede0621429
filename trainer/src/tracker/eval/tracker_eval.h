// How well a tracker file does on real depth against a reference skeleton of every frame
// (`puppet-train tracker eval`): the runtime itself runs the file, as a kiosk would, over
// each depth sequence from a fresh start; per joint, the share of frames within 10 cm of the
// reference (joints the reference is confident of, >= 0.5, as tracker-notes.md says to
// score; and over all frames, for the trunk joints the reference mostly only infers), the
// mean error, and left/right swaps.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "model/geometry.h"
#include "tracker/real/msr_frames.h"

namespace puppet::trainer::tracker {

struct JointScore {
  std::size_t scored = 0;  // frames where the reference is confident (>= 0.5)
  std::size_t within = 0;  // ... and the tracker within the distance
  double error_sum_mm = 0;
  std::size_t all = 0, all_within = 0;  // every frame with a reference position
  double share() const { return scored ? static_cast<double>(within) / scored : 0; }
  double share_all() const { return all ? static_cast<double>(all_within) / all : 0; }
  double mean_error_mm() const { return scored ? error_sum_mm / scored : 0; }
  void add(const JointScore& o);
};

struct SequenceScore {
  std::string name;
  std::size_t frames = 0;
  std::size_t frames_without_user = 0;      // the tracker said nobody was there
  std::size_t swap_frames = 0;              // frames with a left/right pair swapped
  std::array<std::size_t, 8> pair_swaps{};  // per left_right_pairs() entry
  std::size_t sides_kept_frames = 0;        // frames the skeleton step swapped chains back
  std::array<JointScore, 20> joints{};
  void add(const SequenceScore& o);
  // Over every joint: the share of confident reference joints within the distance.
  double share() const;
};

// One frame kept for the picture: the working depth, the parts of the sampled pixels, and
// both skeletons.
struct EvalPicture {
  std::string name;                     // "a01_s09_e01#12"
  std::vector<std::uint16_t> depth_mm;  // 320 x 240
  std::vector<std::uint32_t> sample_pixel;
  std::vector<std::uint8_t> sample_part;
  std::uint16_t stride = 1;
  std::array<formats::Vec3, 20> reference{}, tracked{};
  std::array<std::uint8_t, 20> tracking{};  // puppet_tracking
};

struct EvalOptions {
  double mm_per_count = kMsrMillimetresPerCount;
  double within_mm = 100;
  int pictures_per_sequence = 0;  // frames kept, evenly spaced
};

// Runs the tracker file over the pair's depth (the bytes must be 8-byte aligned); throws
// std::invalid_argument when the runtime refuses the file, FormatError for bad data.
SequenceScore evaluate_sequence(const std::vector<std::uint8_t>& tracker_file,
                                const DepthSkeletonPair& pair, const EvalOptions& options,
                                std::vector<EvalPicture>* pictures = nullptr);

// The Kinect v1 left/right pairs (left joint, right joint) a swap is counted on.
const std::array<std::array<int, 2>, 8>& left_right_pairs();

}  // namespace puppet::trainer::tracker
