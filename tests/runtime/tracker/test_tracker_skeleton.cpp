// The joint steps on votes and joints made by hand: mean shift's densest mode and its
// confidence, the vote lists' thinning, and the skeleton step's left/right check, outliers
// (bone length, step), filter lag and tracking states.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "tracker/forest_job.h"
#include "tracker/mean_shift_job.h"
#include "tracker/open_tracker.h"
#include "tracker/skeleton_job.h"
#include "tracker/tracker_math.h"
#include "tracker_fixtures.h"

using namespace puppet;
using namespace puppet::test::tracker;
using rt::Vec3Mm;
using rtk::JointMode;

namespace {

// An upright user 2 m away, the user's left side at negative x.
constexpr int kPose[20][3] = {
    {0, 0, 2000},      {0, 100, 2000},     {0, 400, 2000},     {0, 560, 2000},
    {-170, 360, 2000}, {-230, 100, 2000},  {-230, -150, 2000}, {-270, -230, 2000},
    {170, 360, 2000},  {230, 100, 2000},   {230, -150, 2000},  {270, -230, 2000},
    {-90, -60, 2000},  {-100, -480, 2000}, {-100, -880, 2000}, {-100, -940, 1900},
    {90, -60, 2000},   {100, -480, 2000},  {100, -880, 2000},  {100, -940, 1900}};

void pose_modes(JointMode* m, uint16_t confidence = 32768) {
  for (int j = 0; j < 20; ++j) {
    m[j].position = {kPose[j][0], kPose[j][1], kPose[j][2]};
    m[j].confidence_q15 = confidence;
  }
}

Vec3Mm at(const puppet_user_frame& u, int j) {
  return {u.position_mm[j][0], u.position_mm[j][1], u.position_mm[j][2]};
}

double distance(const Vec3Mm& a, const Vec3Mm& b) {
  return std::sqrt(double(a.x - b.x) * (a.x - b.x) + double(a.y - b.y) * (a.y - b.y) +
                   double(a.z - b.z) * (a.z - b.z));
}

}  // namespace

TEST_CASE("mean shift takes the densest mode and the share of weight around it") {
  VoteLists v;
  // Joint 5: 30 votes of weight 10 around x = 0, 20 of weight 30 around x = 500.
  for (int i = 0; i < 30; ++i) v.add(5, 1, -15 + i, 0, 2000, 10);
  for (int i = 0; i < 20; ++i) v.add(5, 1, 490 + i, 0, 2000, 30);
  for (auto& j : v.joints) j.bandwidth_mm = 100;
  const Vec3Mm hints[20] = {};
  v.run(hints, 1u << 5);  // a seed at (0, 0, 0): far from both, it finds nothing
  const JointMode* modes = v.modes;
  // The mean (x = 333) has no vote within 100 mm; the heaviest vote climbs to the heavy
  // cluster's mean, 499.5 rounded away from zero; it holds 600 of the 900.
  CHECK(modes[5].position.x == 500);
  CHECK(modes[5].position.y == 0);
  CHECK(modes[5].position.z == 2000);
  CHECK(modes[5].confidence_q15 == 21845);  // 600 / 900 * 32768 = 21845.3
  CHECK(modes[4].confidence_q15 == 0);
  // Seeded at the light cluster, the heavy one still wins.
  Vec3Mm near_light[20] = {};
  near_light[5] = {0, 0, 2000};
  v.run(near_light, 1u << 5);
  CHECK(modes[5].position.x == 500);
}

TEST_CASE("a full vote list thins itself to every 2^k-th arrival") {
  TrackerContents c = hand_tracker();
  c.settings.vote_capacity = 16;
  const puppet::test::ModelBytes bytes = bytes_of(c);
  rtk::TrackerView view;
  rtk::Problem problem;
  REQUIRE(rtk::open_tracker(bytes.data(), bytes.size(), &view, &problem));
  // 100 samples on the lower part of a flat person: each votes once, for HipCenter.
  std::vector<std::uint16_t> depth(320 * 240, c.settings.probe_far_mm);
  std::vector<std::uint32_t> samples;
  for (int row = 100; row < 200; ++row) {
    for (int col = 150; col < 170; ++col) depth[row * 320 + col] = 2000;
  }
  for (int k = 0; k < 100; ++k) samples.push_back((150 + k / 10) * 320 + 150 + k % 10);
  std::vector<std::uint8_t> parts(100);
  std::vector<rtk::Vote> votes(20 * 16);
  rtk::VoteList lists[20];
  rtk::ForestJob forest;
  forest.file = &view;
  forest.person_depth = {depth.data(), depth.size()};
  forest.samples = {samples.data(), samples.size()};
  forest.parts = {parts.data(), parts.size()};
  forest.votes = {votes.data(), votes.size()};
  forest.capacity = 16;
  forest.lists = {lists, 20};
  REQUIRE(forest.Run());
  // 16 fill it; at arrival 16, 32 and 64 it halves: arrivals 0, 8, ..., 96 remain.
  REQUIRE(lists[0].count == 13);
  CHECK(lists[0].seen == 100);
  CHECK(lists[0].keep_mask == 7);
  for (std::uint32_t i = 0; i < 13; ++i) {
    const int k = static_cast<int>(8 * i);
    const rtk::Camera camera = {c.settings.focal_q16, c.settings.center_x_q16,
                                c.settings.center_y_q16};
    const Vec3Mm s = rtk::surface_point(camera, 150 + k % 10, 150 + k / 10, 2000);
    INFO("vote " << i);
    CHECK(votes[i].x == s.x);
    CHECK(votes[i].y == s.y);
    CHECK(votes[i].z == 2060);
    CHECK(votes[i].weight == 100u * ((2000u * 2000u + 8192u) >> 14));
  }
  CHECK(lists[rtk::kHead].count == 0);
}

TEST_CASE("left and right swapped against the last frame are swapped back") {
  Skeleton s;
  JointMode m[20];
  pose_modes(m);
  s.step(m);
  CHECK_FALSE(s.swapped);
  // The forest mixes the arms up: each left arm joint where the right one is, and back.
  for (int j = 4; j < 8; ++j) std::swap(m[j], m[j + 4]);
  const puppet_user_frame u = s.step(m);
  CHECK(s.swapped);
  for (int j = 0; j < 20; ++j) {
    INFO("joint " << j);
    CHECK(u.position_mm[j][0] == kPose[j][0]);
    CHECK(u.tracking[j] == PUPPET_TRACKED);
  }
  // Arms nearly together (within the margin of each other): nothing to tell, no swap.
  Skeleton close;
  pose_modes(m);
  for (int j = 4; j < 8; ++j) m[j].position.x = -20, m[j + 4].position.x = 20;
  close.step(m);
  for (int j = 4; j < 8; ++j) std::swap(m[j], m[j + 4]);
  close.step(m);
  CHECK_FALSE(close.swapped);
}

TEST_CASE("hands that cross do not carry the shoulders across") {
  // Arms folded across: the elbows, wrists and hands each where the other side's were, the
  // shoulders where they were. The arms hang from the shoulders (their joints are sought
  // within their parents' reach), so the shoulders alone decide, and keep. Tested as a whole
  // arm, the three crossed pairs (kept: 2 * 460^2 + 2 * 460^2 + 2 * 540^2 = 1429600 mm^2)
  // outweigh the shoulders (swapped: 2 * 340^2 = 231200, less than half), and the whole arms,
  // shoulders and all, would swap.
  Skeleton s;
  JointMode m[20];
  pose_modes(m);
  s.step(m);
  for (int j = 5; j < 8; ++j) std::swap(m[j].position, m[j + 4].position);
  const puppet_user_frame u = s.step(m);
  CHECK_FALSE(s.swapped);
  CHECK(u.position_mm[rtk::kShoulderLeft][0] == kPose[rtk::kShoulderLeft][0]);
  CHECK(u.position_mm[rtk::kElbowLeft][0] > 0);  // as the forest put it
  // Without the flags the whole arm is tested: it swaps.
  Skeleton whole;
  for (rtk::TrackerJoint& j : whole.joints) j.flags &= ~rtk::kJointWithinReach;
  pose_modes(m);
  whole.step(m);
  for (int j = 5; j < 8; ++j) std::swap(m[j].position, m[j + 4].position);
  whole.step(m);
  CHECK(whole.swapped);
}

TEST_CASE("a joint off its bone or too fast is an outlier: inferred, pulled back") {
  Skeleton s;
  JointMode m[20];
  pose_modes(m);
  for (int i = 0; i < 10; ++i) s.step(m);  // the bones measured on tracked frames
  REQUIRE(s.state.bone_frames[rtk::kWristLeft] == 10);
  CHECK(s.state.bone_q4[rtk::kWristLeft] == 250 * 16);  // the forearm: 250 mm
  // The left wrist's votes land 200 mm further along the forearm (a 450 mm forearm): too
  // long for its measured 250 mm + 25 %, so it is placed at 312 mm, then filtered.
  m[rtk::kWristLeft].position.y -= 200;
  const puppet_user_frame u = s.step(m);
  CHECK(u.tracking[rtk::kWristLeft] == PUPPET_INFERRED);
  const double forearm = distance(at(u, rtk::kWristLeft), at(u, rtk::kElbowLeft));
  CHECK(forearm > 250);
  CHECK(forearm <= 313);
  CHECK(u.tracking[rtk::kElbowLeft] == PUPPET_TRACKED);
  CHECK(s.state.bone_q4[rtk::kWristLeft] == 250 * 16);  // an outlier is not measured

  // The hip centre's votes jump a metre: it moves at most max_step_mm (200) a frame toward
  // them, inferred while they are farther than that.
  Skeleton hip;
  pose_modes(m);
  hip.step(m);
  m[0].position.x += 1000;
  for (int i = 1; i <= 6; ++i) {
    const puppet_user_frame v = hip.step(m);
    INFO("frame " << i);
    if (i <= 4) {
      CHECK(v.position_mm[0][0] == 200 * i);
      CHECK(v.tracking[0] == PUPPET_INFERRED);
    } else {
      CHECK(v.position_mm[0][0] == 1000);
      CHECK(v.tracking[0] == PUPPET_TRACKED);
    }
  }
}

TEST_CASE("the filter smooths jitter and keeps a moving joint close") {
  Skeleton s;
  JointMode m[20];
  pose_modes(m);
  s.step(m);
  // A still hip centre read with +-6 mm jitter: the output moves less than the input.
  double in = 0, out = 0;
  for (int i = 0; i < 40; ++i) {
    m[0].position.x = i % 2 ? 6 : -6;
    const puppet_user_frame u = s.step(m);
    in += 6;
    out += std::abs(u.position_mm[0][0]);
  }
  CHECK(out < 0.6 * in);
  // Moving at 30 mm a frame (0.9 m/s) it trails by about 16 mm (smoothing 0.5 alone would
  // trail by 30); at 170 mm a frame (past twice its 80 mm bandwidth), not at all.
  Skeleton moving;
  pose_modes(m);
  moving.step(m);
  int lag = 0;
  for (int i = 1; i <= 30; ++i) {
    m[0].position.x = 30 * i;
    lag = 30 * i - moving.step(m).position_mm[0][0];
  }
  std::printf("measured: filter lag %d mm at 30 mm per frame\n", lag);
  CHECK(lag > 0);
  CHECK(lag <= 20);
  Skeleton fast;
  pose_modes(m);
  fast.step(m);
  for (int i = 1; i <= 5; ++i) {
    m[0].position.x = 170 * i;
    CHECK(fast.step(m).position_mm[0][0] == 170 * i);
  }
}

TEST_CASE("tracking states follow the confidence; a joint lost keeps its place") {
  Skeleton s;
  JointMode m[20];
  pose_modes(m);
  s.step(m);
  m[rtk::kHandLeft].confidence_q15 = s.settings.tracked_q15 - 1;    // inferred
  m[rtk::kHandRight].confidence_q15 = s.settings.inferred_q15 - 1;  // not tracked
  m[rtk::kHandRight].position = {0, 0, 0};
  const puppet_user_frame u = s.step(m);
  CHECK(u.tracking[rtk::kHandLeft] == PUPPET_INFERRED);
  CHECK(u.tracking[rtk::kHandRight] == PUPPET_NOT_TRACKED);
  CHECK(u.position_mm[rtk::kHandRight][0] == kPose[rtk::kHandRight][0]);  // its last place
  CHECK(u.tracking[rtk::kWristRight] == PUPPET_TRACKED);
}
