// User frames at a fixed rate. The runtime sees frames at one model rate (30 fps); training
// data comes at others (MSR Action3D 15 fps, UTKinect at irregular frame numbers), so every
// example is brought to the model rate before features are computed, or a window of "w
// frames" would mean a different time span per dataset.
//
// Output frame k lies at t0 + k / fps, from the first input frame's time t0 up to the last
// input frame's time. Each output frame interpolates its two input neighbours (the last
// input frame at or before it and the first after it) linearly in time, joint by joint:
//   - the tracking state is the worse of the two neighbours' (NotTracked < Inferred < Tracked);
//   - a NotTracked neighbour carries no position (the importers put such joints at the
//     origin), so when exactly one neighbour is NotTracked the joint takes the other one's
//     position instead of a blend toward a meaningless point (its state stays NotTracked);
//   - across a gap longer than `max_gap_s` (nobody was tracked) nothing is invented: the
//     frame takes the nearer neighbour's positions and every joint is NotTracked.
// A segment [first, last] covers the output frames whose times lie within its input frames'
// times [t_first, t_last]; a segment too short to cover any output frame keeps the output
// frame nearest to its middle, so no label is lost.
#pragma once

#include <vector>

#include "model/recording.h"

namespace puppet::trainer {

struct ResampleOptions {
  double fps = 30;         // the model rate
  double max_gap_s = 0.5;  // longer gaps between input frames are not interpolated
};

// Throws std::invalid_argument for a rate that is not finite and positive, or frames whose
// times decrease or whose joint counts differ.
std::vector<formats::UserFrame> resample_frames(const std::vector<formats::UserFrame>& frames,
                                                const ResampleOptions& options = {});

// The recording at the model rate: frames resampled, segments mapped, metadata kept (plus
// "resampled_fps").
formats::Recording resample_recording(const formats::Recording& recording,
                                      const ResampleOptions& options = {});

struct FrameSpan {
  std::size_t first = 0;  // inclusive
  std::size_t last = 0;   // inclusive
};

// The output frames (of resample_frames(input, options)) that input frames [first, last]
// cover, by the segment rule above. `input` must be non-empty and last < input.size().
FrameSpan resampled_span(const std::vector<formats::UserFrame>& input, std::size_t first,
                         std::size_t last, const ResampleOptions& options = {});

}  // namespace puppet::trainer
