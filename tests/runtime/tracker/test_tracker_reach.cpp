// The arms within reach (kJointWithinReach): a joint's mode sought only among its votes within
// bone_max_mm + bandwidth_mm of its parent as placed this frame, on votes laid by hand (every
// figure worked out below): a raised wrist's few votes against the many a hanging hand's
// neighbours cast, a parent without votes, and the confidence among the votes within reach.
#include <catch2/catch.hpp>

#include "mode_checks.h"
#include "tracker/mean_shift_job.h"
#include "tracker_fixtures.h"

using namespace puppet;
using namespace puppet::test::tracker;

namespace {

// The right elbow at shoulder height; WristRight's votes: 30 at hip height (where the pixels
// beside a hanging hand vote), 10 where the raised forearm ends.
void raised_wrist(VoteLists* v, bool elbow_voted) {
  if (elbow_voted) v->add(rtk::kElbowRight, 10, 200, 100, 2000, 10);
  v->add(rtk::kWristRight, 30, 250, -400, 2000, 10);
  v->add(rtk::kWristRight, 10, 220, 380, 1950, 10);
}

}  // namespace

TEST_CASE("a wrist is sought within its forearm's reach of the elbow placed this frame") {
  // The defaults: ElbowRight -> WristRight bones up to 350 mm, bandwidth 65: reach 415 mm.
  VoteLists v;
  REQUIRE((v.joints[rtk::kWristRight].flags & rtk::kJointWithinReach) != 0);
  REQUIRE(v.joints[rtk::kWristRight].bone_max_mm + v.joints[rtk::kWristRight].bandwidth_mm == 415);
  raised_wrist(&v, true);
  v.run();
  check_mode(v, rtk::kElbowRight, 200, 100, 2000, 32768);
  // The hip-height votes are 502 mm from the elbow (50 across, 500 down): out of reach. The
  // raised ones are 286 away (20, 280, 50): all of what is read, in one ball.
  check_mode(v, rtk::kWristRight, 220, 380, 1950, 32768);

  // Without the flag the wrist reads every vote: the mean (242.5, -205, 1987.5) has none
  // within 65 mm; the heaviest, the first of equals (a hip-height vote), climbs to the 30 there:
  // 300 of the 400, 0.75 * 32768 = 24576.
  VoteLists own;
  raised_wrist(&own, true);
  for (rtk::TrackerJoint& j : own.joints) j.flags &= ~rtk::kJointWithinReach;
  own.run();
  check_mode(own, rtk::kWristRight, 250, -400, 2000, 24576);
}

TEST_CASE("a parent without votes bounds nothing") {
  VoteLists v;
  raised_wrist(&v, false);
  v.run();
  check_mode(v, rtk::kElbowRight, 0, 0, 0, 0);
  check_mode(v, rtk::kWristRight, 250, -400, 2000, 24576);
}

TEST_CASE("the confidence is the mode's share of the votes within reach") {
  // 10 more raised votes 100 mm to the side of the first 10 (still within reach: 20+100 across):
  // two balls of 100 each within reach; the mean (270, 380, 1950) lies 50 from both, so its
  // ball holds all 200 and stays (the mean of those is itself): confidence 1. Move them 150
  // away instead: the mean (295, ...) is 75 from each, its ball empty; the heaviest (the first
  // raised vote) keeps its own 10: 100 of 200, 16384.
  VoteLists near;
  raised_wrist(&near, true);
  near.add(rtk::kWristRight, 10, 320, 380, 1950, 10);
  near.run();
  check_mode(near, rtk::kWristRight, 270, 380, 1950, 32768);
  VoteLists apart;
  raised_wrist(&apart, true);
  apart.add(rtk::kWristRight, 10, 370, 380, 1950, 10);
  apart.run();
  check_mode(apart, rtk::kWristRight, 220, 380, 1950, 16384);
}
