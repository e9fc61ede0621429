// Synthetic training frames for the tracker, as one call: a recipe names the poses (pose
// sources, thinned), the bodies (sampled from ranges), where people stand in front of the
// sensor, and the sensor model; each frame is one pose on one body at one place, rendered
// as a Kinect v1 sees it (person_render.h).
//
// Deterministic in the recipe: frame k depends on the seed and k alone (random_stream.h),
// so the frames are the same bytes whatever the thread count and on every machine. Frame k
// takes the poses in a shuffled order, a fresh shuffle every pass through them, so every
// pose is used before any is used again.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "classify/progress.h"
#include "tracker/depth_camera.h"
#include "tracker/labelled_frame.h"
#include "tracker/synthetic/body_shape.h"
#include "tracker/synthetic/kinect_depth.h"
#include "tracker/synthetic/person_render.h"
#include "tracker/synthetic/pose_set.h"
#include "tracker/synthetic/posing.h"

namespace puppet::trainer::tracker::synthetic {

struct PlacementRanges {
  Range distance_mm{1200, 4000};  // the hip centre's distance ahead of the sensor
  double margin_px = 40;          // the hip centre at least this far inside the image's sides
  Range yaw_deg{-70, 70};         // turned from facing the sensor; + toward the person's left
  Range sensor_height_mm{600, 1800};
  // The sensor's tilt: aimed at the person's middle, give or take this (degrees, + down),
  // within the Kinect motor's +-27 degrees.
  Range aim_error_deg{-8, 8};
  Range floor_cut_mm{0, 40};  // the foreground cut takes the soles within this of the floor
};

// The sensor model per frame: between depth as clean as MSR Action3D's (no noise beyond
// the disparity steps, no jitter, dropouts or shadows: what the calibration found) and a
// Kinect v1 by the published models (Khoshelham's noise, half-pixel jitter, shadows,
// dropouts at edges, holes), so the tracker meets both.
struct SensorRanges {
  SensorSettings base;      // what is not sampled
  Range noise_scale{0, 1};  // on Khoshelham's sigma
  Range jitter_px{0, 0.5};
  Range bleed_px{0.6, 1.5};
  Range edge_dropout{0, 0.1};
  double shadows = 0.5;  // the share of frames with the projector's shadows
  Range holes_per_frame{0, 1.5};
};

// One frame's sensor.
SensorSettings sample_sensor(const SensorRanges& ranges, RandomStream& random);

struct SyntheticRecipe {
  std::size_t frames = 10000;  // about 230 KB each when kept (for_each_training_frame keeps none)
  std::uint64_t seed = 1;
  int threads = 2;
  DepthCamera camera;
  PoseSources poses;
  BodyRanges bodies;
  std::size_t body_count = 300;  // distinct bodies (a frame's subject is its body's index)
  PlacementRanges placement;
  SensorRanges sensor;
};

// What was made, for the trainer's log and the docs.
struct SyntheticSummary {
  PoseSet poses;             // the poses frames were rendered in (their counts by source)
  LabelAgreement agreement;  // over every frame
};

using FrameSink = std::function<void(std::size_t index, LabelledFrame&& frame)>;

// Renders the recipe's frames, handing each to `sink` in index order on the calling thread
// (so a trainer can keep what it needs of a frame and let the rest go). Progress reports
// "synthetic frames", done of total.
SyntheticSummary for_each_training_frame(const SyntheticRecipe& recipe, const FrameSink& sink,
                                         const ProgressFn& progress = {});

// All of the recipe's frames at once (about 230 KB each).
std::vector<LabelledFrame> render_training_frames(const SyntheticRecipe& recipe,
                                                  const ProgressFn& progress = {},
                                                  SyntheticSummary* summary = nullptr);

// What frame `index` of the recipe shows: which pose on which body, where, seen by which
// sensor settings.
struct FramePlan {
  std::size_t pose = 0, body = 0;
  Joints joints{};  // camera space
  Placement placement;
  double floor_cut_mm = 0;
  SensorSettings sensor;
};
FramePlan plan_frame(const SyntheticRecipe& recipe, const PoseSet& poses,
                     const std::vector<BodyShape>& bodies, std::size_t index);

// One frame as the recipe makes frame `index`, given the recipe's poses and bodies (for
// tests and pictures).
LabelledFrame render_training_frame(const SyntheticRecipe& recipe, const PoseSet& poses,
                                    const std::vector<BodyShape>& bodies, std::size_t index,
                                    LabelAgreement* agreement = nullptr);

// The recipe's bodies.
std::vector<BodyShape> recipe_bodies(const SyntheticRecipe& recipe);

}  // namespace puppet::trainer::tracker::synthetic
