// Tracking loss: joints dropped, then inferred, the user leaving, impossible values, the
// user returning. The character never jumps: no output rotation turns by more than the
// model's blend limit between frames, the root never moves more than its limit, and the
// user's drive fades out and back in over the model's ease frames.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <vector>

#include "instance_harness.h"
#include "tiny_model.h"

using namespace puppet;

namespace {

enum class Phase { Tracked, ArmDropped, ArmInferred, Away, Garbage, Back };

Phase phase_of(int f) {
  if (f < 40) return Phase::Tracked;
  if (f < 50) return Phase::ArmDropped;
  if (f < 60) return Phase::ArmInferred;
  if (f < 90) return Phase::Away;
  if (f < 100) return Phase::Garbage;
  return Phase::Back;
}

puppet_user_frame frame_at(int f) {
  puppet_user_frame u = test::standing_user(0.25 * f);
  // The user's right elbow, wrist and hand (the shoulder is the torso's). The tiny model
  // mirrors, so the user's right side drives the character's left: Ear.L.
  const int right_arm[] = {9, 10, 11};
  switch (phase_of(f)) {
    case Phase::ArmDropped:
      for (int j : right_arm) {
        u.tracking[j] = PUPPET_NOT_TRACKED;
        u.position_mm[j][0] = u.position_mm[j][1] = u.position_mm[j][2] = 0;
      }
      break;
    case Phase::ArmInferred:
      for (int j : right_arm) u.tracking[j] = PUPPET_INFERRED;
      break;
    case Phase::Away:
      u.user_present = 0;
      break;
    case Phase::Garbage:
      for (auto& p : u.position_mm) p[0] = (f % 2) ? INT32_MAX : -50000;
      break;
    default:
      break;
  }
  return u;
}

}  // namespace

TEST_CASE("tracking loss: nothing jumps, the drive eases out and back in") {
  const test::ModelBytes model = test::tiny_model();
  test::Harness h(model);
  const double limit = h.max_step_rad();
  const std::int32_t limit_mm = h.max_step_mm();
  const int ease = 15;  // the tiny model's ease_frames
  std::vector<std::int32_t> previous = h.rotations();
  std::int32_t previous_root[3] = {0, 0, 0};
  double worst_turn = 0;
  for (int f = 0; f < 160; ++f) {
    REQUIRE(h.step(frame_at(f)) == PUPPET_OK);
    const puppet_character_pose& pose = h.pose();
    if (f > 0) {
      for (std::uint32_t j = 0; j < h.info().character_joints; ++j) {
        const double turn = test::angle_between_q30(&previous[4 * j], &h.rotations()[4 * j]);
        worst_turn = std::max(worst_turn, turn);
        INFO("frame " << f << " joint " << j);
        // The limit is met to within the rounding of the quaternions (a few q30 LSB).
        CHECK(turn <= limit + 1e-6);
      }
      for (int c = 0; c < 3; ++c) {
        CHECK(std::abs(pose.root_translation_mm[c] - previous_root[c]) <= limit_mm);
      }
    }
    previous = h.rotations();
    for (int c = 0; c < 3; ++c) previous_root[c] = pose.root_translation_mm[c];

    INFO("frame " << f << ": user weight " << pose.user_weight_q15);
    if (f == 39) CHECK(pose.user_weight_q15 == 32768);  // Ear.L fully driven
    // Ten frames without the right forearm: Ear.L has eased 10 / 15 of the way out, so the
    // largest drive is Ear.R's (weight 0.75, the left arm still tracked).
    if (f == 49) CHECK(pose.user_weight_q15 == 24576);
    if (f == 60 + ease - 1) CHECK(pose.user_weight_q15 == 0);  // away: all eased out
    if (f >= 60 + ease && f < 100) CHECK(pose.user_weight_q15 == 0);
    if (f == 100 + ease) CHECK(pose.user_weight_q15 == 32768);  // back, fully driven
  }
  std::printf("[measured] tracking loss: largest turn between frames %.6f rad (limit %.6f)\n",
              worst_turn, limit);
  // The test exercises the limit: some frame turns by the largest step allowed.
  CHECK(worst_turn > 0.5 * limit);
}
