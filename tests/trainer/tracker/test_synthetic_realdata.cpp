// The synthetic body against real depth (MSR Action3D, the calibration subjects s01-s04,
// s07, s08; never the tracker's test subjects s09, s10): posed with the reference skeleton,
// rendered with the library's defaults, the figures stay within the bounds measured when
// the defaults were fitted (docs/tracker/synthetic.md, where measure_synthetic prints them
// in full).
#include <catch2/catch.hpp>

#include <cmath>

#include "datasets/datasets.h"
#include "test_paths.h"
#include "tracker/synthetic/calibration.h"
#include "tracker/synthetic/training_frames.h"
#include "training/user_motion.h"

using namespace puppet;
using namespace puppet::trainer::tracker;
using namespace puppet::trainer::tracker::synthetic;

TEST_CASE("calibration subjects leave out the tracker's test subjects") {
  CHECK(calibration_subjects().count(9) == 0);
  CHECK(calibration_subjects().count(10) == 0);
  CHECK(calibration_subjects().size() == 6);
}

TEST_CASE("the default body and sensor look like real depth of the same skeletons") {
  const std::vector<DepthSkeletonPair> pairs = find_msr_pairs(
      test::shared_data("depth/msr-action3d-full"),
      test::shared_data("kinect-skeleton/msr-action3d-full"), calibration_subjects());
  REQUIRE(pairs.size() > 300);
  for (const DepthSkeletonPair& p : pairs) REQUIRE(calibration_subjects().count(p.subject) == 1);
  CalibrationOptions o;
  o.frame_step = 20;
  const CalibrationFigures f = compare_with_real(pairs, DepthCamera{}, o);
  REQUIRE(f.frames > 600);
  INFO("IoU mean " << f.iou_mean << ", median " << f.iou_median << ", 10th percentile "
                   << f.iou_p10);
  CHECK(f.iou_mean >= 0.75);
  CHECK(f.iou_p10 >= 0.64);
  for (int s = 0; s < kWidthSites; ++s) {
    INFO(width_site_name(s) << ": real " << f.real_width_mm[s] << " mm, synthetic "
                            << f.synthetic_width_mm[s] << " mm, " << f.width_samples[s]
                            << " samples");
    CHECK(f.width_samples[s] > 50);
    CHECK(f.synthetic_width_mm[s] / f.real_width_mm[s] > 0.9);
    CHECK(f.synthetic_width_mm[s] / f.real_width_mm[s] < 1.15);
  }
  CHECK(std::fabs(f.synthetic_chest_front_mm - f.real_chest_front_mm) < 20);
  CHECK(std::fabs(f.synthetic_head_top_mm - f.real_head_top_mm) < 12);
  // Pixels per frame: the whole person within 15 %, and the feet (which the floor cut
  // trims) within 30 %.
  double real = 0, synthetic = 0;
  for (int p = 0; p < kPartCount; ++p) real += f.real_pixels[p], synthetic += f.synthetic_pixels[p];
  CHECK(synthetic / real == Approx(1).margin(0.15));
  const double feet = f.synthetic_pixels[kFootLeft] + f.synthetic_pixels[kFootRight];
  CHECK(feet / (f.real_pixels[kFootLeft] + f.real_pixels[kFootRight]) == Approx(1).margin(0.3));
  // Texture and edges.
  CHECK(std::fabs(f.synthetic_texture.zero - f.real_texture.zero) < 0.07);
  CHECK(std::fabs(f.synthetic_texture.small - f.real_texture.small) < 0.07);
  CHECK(f.synthetic_edge.edge_per_pixel / f.real_edge.edge_per_pixel == Approx(1).margin(0.15));
  CHECK(f.synthetic_edge.spikes_per_1000_edge < 10);
  CHECK(f.synthetic_edge.holes_per_1000 < 2);
  // The labels agree with the solids hit, even with the reference's own joint placement.
  CHECK(f.agreement.fraction() > 0.83);
  CHECK(f.agreement.adjoining_fraction() > 0.93);
}

TEST_CASE("recordings pose synthetic bodies: a dataset file and mocap through load_user_motion") {
  SyntheticRecipe r;
  const formats::Project no_project;  // the CMU and Bandai Namco names are recognised
  r.poses.recordings.push_back(formats::import_dataset(
      test::shared_data("kinect-skeleton/msr-action3d-full/a14_s01_e01_skeleton3D.txt")));
  r.poses.recordings.push_back(trainer::load_user_motion(
      test::shared_data("bvh/bandai-namco/dataset-1_kick_normal_001.bvh"), "", no_project));
  r.poses.performers = 0;
  r.poses.sampled = 0;
  r.frames = 20;
  r.body_count = 4;
  SyntheticSummary summary;
  const std::vector<LabelledFrame> frames = render_training_frames(r, {}, &summary);
  // Thinned at 5 cm: far fewer poses than frames offered, all from the recordings.
  CHECK(summary.poses.from_recordings == summary.poses.poses.size());
  CHECK(summary.poses.poses.size() > 20);
  CHECK(summary.poses.poses.size() < summary.poses.candidates);
  REQUIRE(frames.size() == 20);
  for (const LabelledFrame& f : frames) {
    std::size_t pixels = 0;
    for (std::uint16_t z : f.depth_mm) pixels += z != 0;
    CHECK(pixels > 500);
  }
}
