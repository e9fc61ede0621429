// The poses synthetic frames are rendered in, from every source a recipe names: recordings
// (a puppet recording, a public dataset file, mocap turned into Kinect frames by
// training/user_motion.h), the sample's synthetic performers (models/sample/generator), and
// poses sampled within joint limits. Every pose is made facing (posing.h) and thinned so
// that no two lie closer than a few centimetres: Shotton et al. thinned at 5 cm, measured
// as the largest distance between matching joints once both poses have the same body.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "model/recording.h"
#include "tracker/body_parts.h"
#include "tracker/synthetic/pose_sampler.h"

namespace puppet::trainer::tracker::synthetic {

struct PoseSources {
  // Kinect v1 recordings (Kinect v2 ones are reduced to v1); frames with a joint not
  // tracked at all are left out.
  std::vector<formats::Recording> recordings;
  std::size_t recording_step = 1;  // every n-th frame
  int performers = 6;              // the sample's performers, each a different build
  std::size_t performer_step = 2;  // every n-th frame of their 30 fps performances
  std::size_t sampled = 30000;     // poses sampled within joint limits
  PoseStyles styles;
  double thinning_mm = 50;
};

struct PoseSet {
  std::vector<Joints> poses;  // facing, with an average adult's bone lengths
  std::size_t from_recordings = 0, from_performers = 0, sampled = 0;  // kept, by source
  std::size_t candidates = 0;                                         // before thinning
};

// Every source's poses in order (recordings, performers, sampled), thinned greedily in that
// order. Deterministic in the sources and the seed (the performers' builds, the sampled
// poses).
PoseSet collect_poses(const PoseSources& sources, std::uint64_t seed);

// The largest distance between matching joints of two facing poses with the same body.
double pose_distance(const Joints& a, const Joints& b);

// The indices of `poses` kept when each is dropped that lies within `min_mm` of one kept
// before it (pose_distance).
std::vector<std::size_t> thin_poses(const std::vector<Joints>& poses, double min_mm);

// A pose as the set keeps it: facing, with an average adult's bone lengths.
Joints normalised_pose(const Joints& joints);

}  // namespace puppet::trainer::tracker::synthetic
