// What a Kinect v1 makes of the true depth in front of it (tracker-notes.md, "Synthetic
// depth that looks like a Kinect v1"): 11-bit raw disparity in 1/8-pixel steps, converted to
// mm by the nominal curve z = 1 / (raw * -0.0030711016 + 3.3309495161) m, so the depth comes
// in steps that grow with z squared (about 12 mm at 2 m); axial noise (Khoshelham and
// Elberink's sigma = 1.425e-6 z^2, or Nguyen, Izadi and Lovell's); the projector's shadows
// (no reading where the pattern cannot reach, the projector 75 mm to the sensor's right of
// the IR camera); dropouts at depth discontinuities; random holes.
//
// Noise is added in disparity, where it is the same at every depth under Khoshelham's model
// (sigma = 0.46 raw units), and part of it is spatially smooth: a disparity is found by
// matching a window of the dot pattern, so neighbouring pixels share most of their error.
#pragma once

#include <cstdint>
#include <vector>

#include "tracker/depth_camera.h"
#include "tracker/random_stream.h"
#include "tracker/synthetic/ray_cast.h"

namespace puppet::trainer::tracker::synthetic {

constexpr std::uint16_t kNoReading = 2047;  // the raw value of a pixel without depth

// The nominal curve and its inverse (raw in 1/8 pixels; mm). raw_from_millimetres is not
// rounded; millimetres_from_raw of a raw value at or past the curve's pole (1084) is 0.
double millimetres_from_raw(double raw);
double raw_from_millimetres(double mm);
// How much depth one raw step is at depth `mm`.
double raw_step_mm(double mm);

enum class NoiseModel { Khoshelham, Nguyen };
// Axial standard deviation in mm at depth `mm`.
double axial_sigma_mm(NoiseModel model, double mm);

struct SensorSettings {
  bool quantise = true;
  NoiseModel noise_model = NoiseModel::Khoshelham;
  double noise_scale = 1;           // a factor on the model's sigma (0: no noise)
  double noise_smooth_share = 0.7;  // the share of the noise variance that is smooth ...
  int noise_cell_px = 4;            // ... over cells of this many pixels
  double jitter_px = 0.5;           // standard deviation of the rays' shifts (0: none)
  int jitter_cell_px = 4;           // the shifts' correlation length
  bool shadows = true;
  double baseline_mm = 75;
  // The nearer side of a depth edge spreads over the farther by about this many pixels
  // (varying smoothly along the edge by the spread, over cells of bleed_cell_px): the
  // correlation window matches the nearer surface's dots past its edge, so real
  // silhouettes are wider than the body (docs/tracker/synthetic.md). At most 3 pixels.
  double bleed_px = 1.0, bleed_spread_px = 0.4;
  int bleed_cell_px = 3;
  double edge_dropout = 0.05;  // chance that a pixel at a depth discontinuity has no reading
  double edge_jump_mm = 60;    // a neighbour this much nearer or farther (or none) is one
  double holes_per_frame = 0;  // random holes (blobs of no reading) on what is seen
  double hole_radius_px = 2;   // the largest hole's radius
  double min_mm = 400, max_mm = 8000;  // the range the sensor reads at all
};

// The rays' shifts for one frame, over the window rays will be cast in.
PixelJitter make_jitter(const PixelWindow& window, const SensorSettings& settings,
                        RandomStream& random);

struct SensorImage {
  int width = 0, height = 0;
  std::vector<std::uint16_t> raw;  // 11-bit disparity, kNoReading where none
  std::vector<std::uint16_t> mm;   // the raw value's depth, rounded; 0 where none
};

// The nearer side of every depth edge in `hits` spread over the farther side (bleed_px);
// a pixel it covers takes the nearer depth and solid. Call before `measure`.
void bleed_edges(DepthHits& hits, const SensorSettings& settings, RandomStream& random);

// The sensor's reading of the true depth `hits` (over the whole image; noise is drawn over
// the hits' window only, where anything can have been hit).
SensorImage measure(const DepthHits& hits, const DepthCamera& camera,
                    const SensorSettings& settings, RandomStream& random);

// A unit-variance random field, smooth over cells of `cell` pixels (bilinear between
// independent values at the cells' corners, rescaled to unit variance everywhere); `cell`
// 1 gives independent pixels.
std::vector<float> smooth_field(int width, int height, int cell, RandomStream& random);

}  // namespace puppet::trainer::tracker::synthetic
