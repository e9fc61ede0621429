// The legs' sides (kJointSidesByChain): knees, ankles and feet placed from both legs' votes
// and given their sides by the joints above them, on votes laid by hand (every figure worked
// out below) and through the whole frame on a drawn person whose forest puts each leg's
// votes on the other leg; one leg seen; a hip without votes; weights past 2^32; and the
// skeleton step's last-frame test still putting a whole leg right.
#include <catch2/catch.hpp>

#include <vector>

#include "mode_checks.h"
#include "tracker/mean_shift_job.h"
#include "tracker/skeleton_job.h"
#include "tracker_fixtures.h"

using namespace puppet;
using namespace puppet::test::tracker;
using rt::Vec3Mm;
using rtk::JointMode;

namespace {

void unflag(VoteLists* v) {
  for (rtk::TrackerJoint& j : v->joints) j.flags = 0;
}

// Hips where they are (the user's left at negative x), the knees' votes on the wrong legs:
// KneeLeft's list holds 20 votes at the right knee, KneeRight's 15 at the left knee.
void hips_and_crossed_knees(VoteLists* v) {
  v->add(rtk::kHipLeft, 10, -90, -60, 2000, 10);
  v->add(rtk::kHipRight, 10, 90, -60, 2000, 10);
  v->add(rtk::kKneeLeft, 20, 100, -480, 2000, 10);
  v->add(rtk::kKneeRight, 15, -100, -480, 2000, 10);
}

}  // namespace

TEST_CASE("the knees come from both legs' votes, their sides from the hips") {
  VoteLists v;
  hips_and_crossed_knees(&v);
  // The ankles' votes all in AnkleLeft's list, half on each ankle.
  v.add(rtk::kAnkleLeft, 10, -100, -880, 2000, 10);
  v.add(rtk::kAnkleLeft, 10, 100, -880, 2000, 10);
  v.run();
  check_mode(v, rtk::kHipLeft, -90, -60, 2000, 32768);  // the hips keep their own votes
  check_mode(v, rtk::kHipRight, 90, -60, 2000, 32768);
  // The knees' 35 votes together: their mean (x 14) has none within 65 mm; the heaviest,
  // the first of equals (KneeLeft's list is read first), climbs to x 100 with 200 of the
  // 350. Farther than 130 mm from it: the 15 at x -100 (200 away). x 100 is 10 mm across from
  // HipRight and 190 from HipLeft, so it is KneeRight's. Confidence: each mode's weight
  // over half the pair's, at most 1: 200 / 175 -> 1; 150 / 175 * 32768 = 28086.9.
  check_mode(v, rtk::kKneeLeft, -100, -480, 2000, 28087);
  check_mode(v, rtk::kKneeRight, 100, -480, 2000, 32768);
  // The ankles by the knees just placed: the first mode (x -100, the first heaviest vote)
  // lies under KneeLeft. Each holds half the pair's weight: confidence 1.
  check_mode(v, rtk::kAnkleLeft, -100, -880, 2000, 32768);
  check_mode(v, rtk::kAnkleRight, 100, -880, 2000, 32768);
  check_mode(v, rtk::kFootLeft, 0, 0, 0, 0);  // no votes
  check_mode(v, rtk::kFootRight, 0, 0, 0, 0);

  // Without the flags each joint keeps its own votes: the knees on the wrong legs, and one
  // ankle (AnkleLeft's list holds both; the heaviest's half wins, 0.5), the other none.
  VoteLists own;
  hips_and_crossed_knees(&own);
  own.add(rtk::kAnkleLeft, 10, -100, -880, 2000, 10);
  own.add(rtk::kAnkleLeft, 10, 100, -880, 2000, 10);
  unflag(&own);
  own.run();
  check_mode(own, rtk::kKneeLeft, 100, -480, 2000, 32768);
  check_mode(own, rtk::kKneeRight, -100, -480, 2000, 32768);
  check_mode(own, rtk::kAnkleLeft, -100, -880, 2000, 16384);  // the mean (x 0) finds nothing
  check_mode(own, rtk::kAnkleRight, 0, 0, 0, 0);
}

TEST_CASE("one leg seen: its votes go to the side of the nearer hip, the other has none") {
  VoteLists v;
  v.add(rtk::kHipLeft, 10, -90, -60, 2000, 10);
  v.add(rtk::kHipRight, 10, 90, -60, 2000, 10);
  // The left leg hidden; the right knee's votes, in KneeLeft's list.
  v.add(rtk::kKneeLeft, 20, 100, -480, 2000, 10);
  v.run();
  check_mode(v, rtk::kKneeRight, 100, -480, 2000, 32768);
  check_mode(v, rtk::kKneeLeft, 0, 0, 0, 0);
  // The skeleton step: the right knee tracked, the left one not (at its parent, the hip).
  Skeleton s;
  const puppet_user_frame u = s.step(v.modes);
  CHECK(int{u.tracking[rtk::kKneeRight]} == PUPPET_TRACKED);
  CHECK(int{u.tracking[rtk::kKneeLeft]} == PUPPET_NOT_TRACKED);
  CHECK(u.position_mm[rtk::kKneeLeft][0] == -90);
}

TEST_CASE("a hip without votes decides nothing: the first mode is the left side's") {
  VoteLists v;
  hips_and_crossed_knees(&v);
  v.lists[rtk::kHipRight].count = 0;
  v.run();
  check_mode(v, rtk::kKneeLeft, 100, -480, 2000, 32768);
  check_mode(v, rtk::kKneeRight, -100, -480, 2000, 28087);
}

TEST_CASE("a pair's weight past 2^32 is halved before dividing, not wrapped") {
  // Two full lists of the heaviest votes there are (weight 255 * 3906, the area at 8 m):
  // 8192 * 996030 is near 2^33. Both lists of capacity 4096, 40 mm apart: one mode between.
  const std::uint32_t w = 255u * 3906u;
  VoteLists v(4096);
  v.add(rtk::kKneeLeft, 4096, 0, -480, 2000, w);
  v.add(rtk::kKneeRight, 4096, 40, -480, 2000, w);
  v.run();
  const JointMode* modes = v.modes;
  // The hips have no votes: no side decided, the one mode KneeLeft's, at the mean (x 20).
  CHECK(modes[rtk::kKneeLeft].position.x == 20);
  CHECK(modes[rtk::kKneeLeft].position.y == -480);
  CHECK(modes[rtk::kKneeLeft].confidence_q15 == 32768);
  CHECK(modes[rtk::kKneeRight].confidence_q15 == 0);  // nothing farther than 130 mm
}

TEST_CASE("the knees' sides weigh where they were last frame beside the hips placed now") {
  VoteLists first;
  hips_and_crossed_knees(&first);
  first.run();
  Skeleton s;
  s.step(first.modes);
  CHECK_FALSE(s.swapped);
  // The next frame's forest crosses the hips too. The knees' modes are as in the first frame
  // (x 100 first, then x -100). By the crossed hips alone (HipLeft at x 90) x 100 would be
  // KneeLeft's: keep 2 * (10^2 + 420^2), swap 2 * (190^2 + 420^2), 72000 mm^2 apart. Where the
  // knees were last frame (KneeLeft at x -100) adds 2 * 200^2 = 80000 to keeping: the knees
  // stay on their sides. The skeleton step's test of the whole leg then leaves it: the hips
  // crossed cost 2 * 180^2 = 64800 kept, the knees 80000 swapped. The hips stay crossed this
  // frame (a measured trade: on MSR s09-s10 the hints cut the frames with a side swapped from
  // 45 to 27 of 3799; docs/tracker.md).
  VoteLists next;
  next.add(rtk::kHipLeft, 10, 90, -60, 2000, 10);
  next.add(rtk::kHipRight, 10, -90, -60, 2000, 10);
  next.add(rtk::kKneeLeft, 20, 100, -480, 2000, 10);
  next.add(rtk::kKneeRight, 15, -100, -480, 2000, 10);
  std::uint32_t hinted = 0;
  for (int j = 0; j < 20; ++j) hinted |= s.state.placed[j] ? 1u << j : 0u;
  next.run(s.state.position, hinted);
  CHECK(next.modes[rtk::kKneeLeft].position.x == -100);
  CHECK(next.modes[rtk::kKneeRight].position.x == 100);
  const puppet_user_frame u = s.step(next.modes);
  CHECK_FALSE(s.swapped);
  CHECK(u.position_mm[rtk::kKneeLeft][0] < 0);
  CHECK(u.position_mm[rtk::kKneeRight][0] > 0);

  // Without the hints (no last frame) the crossed hips decide: x 100 is KneeLeft's.
  VoteLists fresh;
  fresh.add(rtk::kHipLeft, 10, 90, -60, 2000, 10);
  fresh.add(rtk::kHipRight, 10, -90, -60, 2000, 10);
  fresh.add(rtk::kKneeLeft, 20, 100, -480, 2000, 10);
  fresh.add(rtk::kKneeRight, 15, -100, -480, 2000, 10);
  fresh.run();
  CHECK(fresh.modes[rtk::kKneeLeft].position.x == 100);
}

TEST_CASE("the whole leg goes back when the last frame says so clearly") {
  VoteLists first;
  hips_and_crossed_knees(&first);
  first.run();
  Skeleton s;
  s.step(first.modes);
  // The next frame: the hips crossed and only one knee seen (no pair, so no hint weighs in):
  // its votes at x 100 go to the nearer (crossed) HipLeft. The whole leg's test: the hips
  // 2 * 180^2 kept against 0 swapped, the knees' pair not usable: the chain swaps back whole.
  VoteLists next;
  next.add(rtk::kHipLeft, 10, 90, -60, 2000, 10);
  next.add(rtk::kHipRight, 10, -90, -60, 2000, 10);
  next.add(rtk::kKneeLeft, 20, 100, -480, 2000, 10);
  std::uint32_t hinted = 0;
  for (int j = 0; j < 20; ++j) hinted |= s.state.placed[j] ? 1u << j : 0u;
  next.run(s.state.position, hinted);
  CHECK(next.modes[rtk::kKneeLeft].position.x == 100);
  const puppet_user_frame u = s.step(next.modes);
  CHECK(s.swapped);
  CHECK(u.position_mm[rtk::kHipLeft][0] == -90);
  CHECK(u.position_mm[rtk::kHipRight][0] == 90);
  CHECK(u.position_mm[rtk::kKneeRight][0] > 0);
}

namespace {

// A person facing the sensor 2 m away (7 mm a pixel): a torso (columns 132..188, rows
// 49..134) at 2000 mm, and below it the knees' part of the legs, short enough that a knee's
// votes are one blob (real knee votes gather so): the left (columns 139..153, the user's
// left at negative x) at 2080, the right (167..181) at 1920, rows 135..150. The forest tells them
// apart by depth alone: v = (0, -4000) mm is off the image, so the feature is z - probe_far_mm
// (10000). z < 1960: the right leg's leaf, which votes KneeLeft; z < 2040: the torso's,
// voting HipCenter and the hips 100 mm to each side and 300 mm down; else the left leg's,
// voting KneeRight: each leg's votes on the other leg.
TrackerContents legs_tracker() {
  TrackerContents c = trainer::tracker::default_tracker_contents();
  c.settings.min_person_pixels = 100;
  c.trees = {{0, 5, 0, 3}};
  c.nodes = {split(0, 0, 0, -4000, -8040, 2), leaf(0), split(0, 0, 0, -4000, -7960, 4), leaf(1),
             leaf(2)};
  c.leaves = {{0, 1, 0, 255, 0}, {1, 3, 1, 255, 0}, {4, 1, 2, 255, 0}};
  c.votes = {{{0, 0, 40}, rtk::kKneeLeft, 100},
             {{0, 0, 60}, rtk::kHipCenter, 100},
             {{-100, -300, 60}, rtk::kHipLeft, 100},
             {{100, -300, 60}, rtk::kHipRight, 100},
             {{0, 0, 40}, rtk::kKneeRight, 100}};
  return c;
}

Scene legs_scene(int shift) {
  Scene s;
  s.box(132 + shift, 49, 188 + shift, 134, 2000);
  s.box(139 + shift, 135, 153 + shift, 150, 2080);
  s.box(167 + shift, 135, 181 + shift, 150, 1920);
  return s;
}

}  // namespace

TEST_CASE("a drawn person whose forest crosses the legs: the chain puts them right") {
  TrackerContents crossed_own = legs_tracker();
  for (rtk::TrackerJoint& j : crossed_own.joints) j.flags = 0;
  TrackerRun chain(bytes_of(legs_tracker())), own(bytes_of(crossed_own));
  for (int f = 0; f < 6; ++f) {
    INFO("frame " << f);
    const Scene s = legs_scene(f & 1);
    const puppet_user_frame u = chain.step(s.image(PUPPET_DEPTH_BACKGROUND_REMOVED));
    const puppet_tracker_trace t = chain.trace();
    REQUIRE(u.user_present == 1);
    // The legs' centres are at x -98 and +98: the modes lie in them, on the right sides.
    CHECK(t.vote_joint_mm[rtk::kHipLeft][0] < 0);
    CHECK(t.vote_joint_mm[rtk::kKneeLeft][0] < -40);
    CHECK(t.vote_joint_mm[rtk::kKneeRight][0] > 40);
    CHECK(u.position_mm[rtk::kKneeLeft][0] < -40);
    CHECK(u.position_mm[rtk::kKneeRight][0] > 40);
    CHECK(t.swapped == 0);  // nothing for the last-frame test to do
    // Each joint on its own votes: the knees on the wrong legs, every frame (the last-frame
    // test keeps them as the first frame had them).
    const puppet_user_frame o = own.step(s.image(PUPPET_DEPTH_BACKGROUND_REMOVED));
    CHECK(o.position_mm[rtk::kKneeLeft][0] > 40);
    CHECK(o.position_mm[rtk::kKneeRight][0] < -40);
  }
}
