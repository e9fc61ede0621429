// Synthetic depth held against real depth: MSR Action3D's depth maps (real silhouettes)
// and the reference tracker's skeleton of the same frames. The synthetic body is posed with
// that very skeleton, where it stood, and rendered through the sensor model; then the two
// frames are compared figure by figure: how well the silhouettes overlap, how many pixels
// each part gets, how wide the torso, head and limbs are, how far the surface lies in front
// of each joint, how the depth varies between neighbouring pixels, how ragged the edge is.
//
// The reference skeleton is itself a tracker's noisy output, so no body matches every
// frame; the figures are means over many frames. Calibrate on subjects s01-s04 and s07-s08
// only: s09 and s10 are the tracker's test subjects.
#pragma once

#include <array>
#include <cstdint>
#include <set>
#include <vector>

#include "tracker/depth_camera.h"
#include "tracker/labelled_frame.h"
#include "tracker/real/msr_frames.h"
#include "tracker/synthetic/body_shape.h"
#include "tracker/synthetic/kinect_depth.h"
#include "tracker/synthetic/person_render.h"

namespace puppet::trainer::tracker::synthetic {

// Widths measured in both frames, mm: the torso across at the chest (the row 35 % of the
// way from the shoulders to the hips) and at the hip joints (arms included where they touch
// it, at both), the head at its
// widest (rows of head pixels down to just below its joint), and each limb across its bone at the
// bone's middle: arms and shins where they stand clear (the run across ends on the background at
// both ends and is mostly of that limb's part), thighs (which seldom do) across their own pixels.
enum WidthSite {
  kChestWidth,
  kHipsWidth,
  kHeadWidth,
  kUpperArmWidth,
  kForearmWidth,
  kThighWidth,
  kShinWidth,
  kWidthSites
};
const char* width_site_name(int site);

// Depth variation inside the person: horizontal neighbours both on the person.
struct Texture {
  double zero = 0;   // fraction of pairs with the same depth
  double small = 0;  // ... differing by 1 to 25 mm
  double jump = 0;   // ... by more than 100 mm
};

// The silhouette's edge: pixels of the person with a 4-neighbour off it, per pixel of the
// person; spikes (person pixels with 3 or 4 neighbours off it) per 1000 edge pixels; holes
// (pixels off the person with 3 or 4 neighbours on it) per 1000 person pixels.
struct EdgeShape {
  double edge_per_pixel = 0, spikes_per_1000_edge = 0, holes_per_1000 = 0;
};

struct CalibrationFigures {
  std::size_t frames = 0;
  double iou_mean = 0, iou_median = 0, iou_p10 = 0;                       // silhouette overlap
  std::array<double, kPartCount> real_pixels{}, synthetic_pixels{};       // mean per frame
  std::array<double, kWidthSites> real_width_mm{}, synthetic_width_mm{};  // means
  std::array<std::size_t, kWidthSites> width_samples{};
  // The joint's depth minus the surface's at the joint's pixel, median, joints with
  // confidence >= 0.5 whose pixel is on the person in both frames.
  std::array<double, 20> real_inset_mm{}, synthetic_inset_mm{};
  std::array<std::size_t, 20> inset_samples{};
  // How far the chest's surface lies in front of the skeleton there (the depth of the point
  // 35 % of the way from the shoulders' midpoint to the hips', minus the surface's), median.
  double real_chest_front_mm = 0, synthetic_chest_front_mm = 0;
  // How far the head's silhouette reaches above the head joint, median.
  double real_head_top_mm = 0, synthetic_head_top_mm = 0;
  Texture real_texture, synthetic_texture;
  EdgeShape real_edge, synthetic_edge;
  LabelAgreement agreement;  // of the synthetic renders
};

// The sensor settings the calibration found closest to MSR Action3D's depth: no noise
// beyond the disparity steps, no jitter, dropouts or shadows, a pixel of bleed.
SensorSettings msr_like_sensor();

struct CalibrationOptions {
  int frame_step = 5;  // every n-th frame of each pair
  BodyShape body;      // its girths; lengths are the skeleton's
  SensorSettings sensor = msr_like_sensor();
  // The synthetic frame loses what lies within this of the floor, taken as level with the
  // sensor and as low as the lowest foot joint less the foot's half height (MSR's own
  // foreground cut took the floor and the soles with it; 60 mm is what fit_floor_cut found).
  double floor_cut_mm = 60;
  std::uint64_t seed = 1;
};

// The figures over every pair's frames.
CalibrationFigures compare_with_real(const std::vector<DepthSkeletonPair>& pairs,
                                     const DepthCamera& camera, const CalibrationOptions& options);

// The same, for frames already read (read_msr_frames).
CalibrationFigures compare_frames(const std::vector<LabelledFrame>& real, const DepthCamera& camera,
                                  const CalibrationOptions& options);

// The girths that make the synthetic widths match the real ones over `real`, `rounds`
// times from `options.body`: the torso across scaled by the chest's ratio of real to
// synthetic width, its depth by the ratio of the chest surface's depths in front of the
// skeleton, the head by its breadth's ratio and moved along the neck by the difference in
// how far it reaches above its joint; each limb's radii so that its two bones' middles take
// their widths; the thighs' tops moved in by half the excess width at the hips' row.
BodyShape fit_girths(const std::vector<LabelledFrame>& real, const DepthCamera& camera,
                     const CalibrationOptions& options, int rounds);

// The sensor model's settings that make the synthetic texture and edges most like the
// real ones over `real`, by a grid search from `options.sensor`: first the noise (its
// scale, smooth share and cell) against the neighbour differences, then the edges (the
// rays' jitter, dropouts at discontinuities, shadows) against the spikes and holes.
SensorSettings fit_sensor(const std::vector<LabelledFrame>& real, const DepthCamera& camera,
                          const CalibrationOptions& options);

// The floor cut (CalibrationOptions::floor_cut_mm) that gives the synthetic feet as many
// pixels as the real ones, by a grid search (0 to 80 mm).
double fit_floor_cut(const std::vector<LabelledFrame>& real, const DepthCamera& camera,
                     const CalibrationOptions& options);

// The subjects the calibration may use (never the tracker's test subjects s09, s10).
const std::set<int>& calibration_subjects();

}  // namespace puppet::trainer::tracker::synthetic
