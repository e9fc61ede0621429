// The trainer's double path (forest_predict.h) against the runtime on the same forest and
// frames: the same samples, parts and strides, and joints within rounding, the legs' chain
// included. A hand-made forest whose weights are whole 255ths and whose offsets are whole
// millimetres, so the export changes nothing but the file's form.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "puppet/tracker.h"
#include "tracker/export/check_export.h"
#include "tracker/export/export_forest.h"
#include "tracker/forest/forest_predict.h"

using namespace puppet::trainer::tracker;
using puppet::formats::Vec3;

namespace {

SplitNode split(std::int16_t v_row, std::int16_t threshold, std::uint32_t next,
                std::int16_t u_row = 0) {
  SplitNode n;
  n.u[1] = u_row;
  n.v[1] = v_row;
  n.threshold_mm = threshold;
  n.next = next;
  return n;
}

SplitNode leaf(std::uint32_t index) {
  SplitNode n;
  n.leaf = true;
  n.next = index;
  return n;
}

LeafD leaf_voting(int part, std::vector<JointVoteD> votes) {
  LeafD l;
  l.parts[static_cast<std::size_t>(part)] = 1;
  l.votes = std::move(votes);
  return l;
}

// Tree 0 tells the legs from the torso by depth (v far off the image: f = z - 10000), each
// leg's leaf voting the other leg's knee and ankle; tree 1 tells the torso's top band (the
// pixel 150 mm above off the person) from the rest, the band voting for the left arm's
// shoulder, elbow and wrist (the last two within their parents' reach).
ForestD hand_forest() {
  ForestD f;
  TreeD legs;
  legs.nodes = {split(-4000, -8040, 2), leaf(0), split(-4000, -7960, 4), leaf(1), leaf(2)};
  legs.leaves = {leaf_voting(3, {{13, {0, 0, 40}, 100 / 255.0}, {14, {0, -100, 40}, 60 / 255.0}}),
                 leaf_voting(1, {{0, {0, 0, 60}, 100 / 255.0},
                                 {12, {-100, -300, 60}, 100 / 255.0},
                                 {16, {100, -300, 60}, 100 / 255.0}}),
                 leaf_voting(2, {{17, {0, 0, 40}, 100 / 255.0}, {18, {0, -100, 40}, 60 / 255.0}})};
  TreeD top;
  top.nodes = {split(0, 1000, 2, -150), leaf(0), leaf(1)};
  top.leaves = {leaf_voting(1, {{2, {0, -30, 60}, 50 / 255.0}}),
                leaf_voting(4, {{3, {0, 50, 60}, 200 / 255.0},
                                {4, {-150, -50, 60}, 30 / 255.0},
                                {5, {-180, -300, 60}, 30 / 255.0},
                                {6, {-180, -560, 60}, 30 / 255.0}})};
  f.trees = {legs, top};
  return f;
}

// The person of test_tracker_legs.cpp (tests/runtime/tracker/), moved by `cols` and `rows`.
std::vector<std::uint16_t> person(int cols, int rows) {
  std::vector<std::uint16_t> mm(320 * 240, 0);
  const auto box = [&](int c0, int r0, int c1, int r1, int z) {
    for (int r = r0 + rows; r <= r1 + rows; ++r) {
      for (int c = c0 + cols; c <= c1 + cols; ++c) {
        mm[static_cast<std::size_t>(r * 320 + c)] = static_cast<std::uint16_t>(z);
      }
    }
  };
  box(132, 49, 188, 134, 2000);
  box(139, 135, 153, 150, 2080);
  box(167, 135, 181, 150, 1920);
  return mm;
}

}  // namespace

TEST_CASE("the double path samples, labels and places joints as the runtime does") {
  puppet::formats::TrackerRecipe recipe;
  recipe.runtime.min_person_pixels = 100;
  recipe.runtime.join_depth_mm = 100;
  const DepthCamera camera;
  const ForestD forest = hand_forest();
  const TrackerContents contents = export_forest(forest, recipe, camera);
  const puppet::trainer::ModelBytes file = tracker_file_bytes(contents);
  puppet_tracker_info info{};
  REQUIRE(puppet_tracker_check(file.data(), file.size(), &info) == PUPPET_OK);
  // The double path's settings as the file holds them (each joint's own bandwidth among them).
  const PredictOptions options = predict_options_of(contents);
  int legs_compared = 0, reach_compared = 0;
  double worst_mm = 0, worst_confidence = 0;
  for (int frame = 0; frame < 4; ++frame) {
    INFO("frame " << frame);
    // A fresh tracker per frame: the runtime's third seed (the last frame's place) is not
    // the double path's.
    std::vector<std::uint64_t> workspace((info.workspace_bytes + 7) / 8);
    puppet_tracker* t = nullptr;
    REQUIRE(puppet_tracker_init(workspace.data(), info.workspace_bytes, file.data(), file.size(),
                                &t) == PUPPET_OK);
    const std::vector<std::uint16_t> mm = person(7 * frame - 9, 5 * (frame & 1) - 3 * frame);
    puppet_depth_image image{};
    image.pixels = mm.data();
    image.width = 320;
    image.height = 240;
    image.format = PUPPET_DEPTH_MM;
    image.flags = PUPPET_DEPTH_BACKGROUND_REMOVED;
    puppet_user_frame user{};
    REQUIRE(puppet_tracker_step(t, &image, &user) == PUPPET_OK);
    puppet_tracker_trace trace{};
    REQUIRE(puppet_tracker_trace_get(t, &trace) == PUPPET_OK);
    REQUIRE(trace.person_found == 1);
    // The person's depth as the runtime cut it.
    std::vector<std::uint16_t> person_mm(320 * 240, 0);
    for (std::size_t i = 0; i < person_mm.size(); ++i) {
      if (trace.mask[i] == 2) person_mm[i] = trace.depth_mm[i];
    }
    const ForestPrediction p = predict_forest(forest, person_mm, 320, 240, camera, options);
    CHECK(p.stride == trace.stride);
    REQUIRE(p.sample_pixel.size() == trace.sampled_pixels);
    for (std::size_t k = 0; k < p.sample_pixel.size(); ++k) {
      REQUIRE(p.sample_pixel[k] == trace.sample_pixel[k]);
      REQUIRE(p.sample_part[k] == trace.sample_part[k]);
    }
    for (std::size_t j = 0; j < 20; ++j) {
      INFO("joint " << j);
      const JointEstimate& e = p.joints[j];
      REQUIRE(e.voted == (trace.vote_confidence_q15[j] > 0));
      if (!e.voted) continue;
      const Vec3 runtime{static_cast<double>(trace.vote_joint_mm[j][0]),
                         static_cast<double>(trace.vote_joint_mm[j][1]),
                         static_cast<double>(trace.vote_joint_mm[j][2])};
      // Whole-millimetre surface points, vote sums and means: within a few millimetres.
      const double d = puppet::formats::norm(e.position_mm - runtime);
      const double dc = std::abs(e.confidence - trace.vote_confidence_q15[j] / 32768.0);
      CHECK(d < 4);
      CHECK(dc < 0.02);
      worst_mm = std::max(worst_mm, d);
      worst_confidence = std::max(worst_confidence, dc);
      if (j == 13 || j == 17) legs_compared += 1;
      if (j == 5 || j == 6) reach_compared += 1;
    }
    // The legs came out on their sides (the leaves have them crossed).
    CHECK(p.joints[13].position_mm.x < 0);
    CHECK(p.joints[17].position_mm.x > 0);
  }
  CHECK(legs_compared == 8);
  CHECK(reach_compared == 8);
  REQUIRE((contents.joints[6].flags & rtk::kJointWithinReach) != 0);
  std::printf("measured: double path vs runtime, joints within %.2f mm, confidences within %.4f\n",
              worst_mm, worst_confidence);
}
