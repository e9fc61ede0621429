// Forward kinematics (the trainer's) of real BVH files against the heights, units and
// directions bvh/SOURCES.md and characters/SOURCES.md give: the test that units, channel
// order and rotation composition are right on data nobody here wrote.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>

#include "bvh/bvh.h"
#include "skeleton/forward_kinematics.h"
#include "test_paths.h"

using namespace puppet::formats;
using puppet::test::shared_data;

namespace {

constexpr double kCmuUnitMm = 56.444;  // 1 CMU unit = 0.056444 m (SOURCES.md)

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

}  // namespace

TEST_CASE("bvh realdata: forward kinematics puts the bodies where SOURCES.md says") {
  auto hips_heights = [](const std::string& path, double scale) {
    const BvhFile f = read_bvh(path, {scale});
    const Character c = to_character(f, "clip");
    const int hips = c.skeleton.find("Hips");
    REQUIRE(hips >= 0);
    std::vector<double> y, z;
    for (std::size_t frame = 0; frame < c.clips[0].frame_count(); ++frame) {
      const auto pose = puppet::trainer::forward_kinematics(c.skeleton, c.clips[0], frame);
      y.push_back(pose.position[hips].y());
      z.push_back(pose.position[hips].z());
    }
    return std::make_pair(y, z);
  };
  // Bandai walk: centimetres, Hips about 90-93 cm up, walking along +Z from about -4 m.
  const auto walk = hips_heights(shared_data("bvh/bandai-namco/dataset-1_walk_normal_001.bvh"), 10);
  const double walk_hips = median(walk.first);
  CHECK(walk_hips > 880);
  CHECK(walk_hips < 940);
  CHECK(walk.second.back() - walk.second.front() > 2000);
  // CMU: the unscaled and the metre files are one skeleton; Hips near a metre either way.
  const double cmu = median(hips_heights(shared_data("bvh/cmu/131_01.bvh"), kCmuUnitMm).first);
  const double cmu_m = median(hips_heights(shared_data("bvh/cmu/scaled_131_03.bvh"), 1000).first);
  CHECK(cmu > 850);
  CHECK(cmu < 1050);
  CHECK(cmu_m == Approx(cmu).epsilon(0.05));
  // Dogs, centimetres: standing Hips about 46-48 cm, lying 6-7 cm.
  const double standing =
      median(hips_heights(shared_data("characters/dog-mocap/D1_001_KAN01_001.bvh"), 10).first);
  const double lying =
      median(hips_heights(shared_data("characters/dog-mocap/D1_003_KAN01_001.bvh"), 10).first);
  CHECK(standing > 420);
  CHECK(standing < 520);
  CHECK(lying > 40);
  CHECK(lying < 90);
  std::printf(
      "median Hips height: Bandai walk %.0f mm, CMU %.0f / %.0f mm, dog standing %.0f mm, "
      "lying %.0f mm; Bandai walk Hips z %.0f -> %.0f mm\n",
      walk_hips, cmu, cmu_m, standing, lying, walk.second.front(), walk.second.back());
}
