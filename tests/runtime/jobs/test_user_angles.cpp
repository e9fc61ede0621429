// UserAnglesJob against the trainer's double path (trainer::user_channels) on synthetic
// poses: the canonical rest pose, random poses of every bone and of the whole body, and the
// degenerate frames docs/fit.md defines (lost user, collapsed bone, upside-down torso,
// collapsed shoulders and hips). Real recordings: test_user_angles_realdata.cpp.
#include <catch2/catch.hpp>

#include <Eigen/Geometry>
#include <random>

#include "model/joint_sets.h"
#include "user_angle_reference.h"

using namespace puppet;
using namespace puppet::rt;
namespace kv1 = formats::kv1;

namespace {

constexpr double kQ28 = 268435456.0;

// Every joint below `joint` (and not it) turned by `rotation` about it.
void turn_below(std::vector<Eigen::Vector3d>& p, int joint, const Eigen::Matrix3d& rotation) {
  const std::vector<int>& parents = formats::kinect_v1().parents;
  const Eigen::Vector3d centre = p[static_cast<std::size_t>(joint)];
  for (int j = joint + 1; j < kv1::Count; ++j) {
    int a = parents[static_cast<std::size_t>(j)];
    while (a > joint) a = parents[static_cast<std::size_t>(a)];
    if (a == joint)
      p[static_cast<std::size_t>(j)] =
          centre + rotation * (p[static_cast<std::size_t>(j)] - centre);
  }
}

Eigen::Matrix3d random_turn(std::mt19937_64& rng, double max_angle) {
  std::normal_distribution<double> normal;
  const Eigen::Vector3d axis(normal(rng), normal(rng), normal(rng));
  const double angle = std::uniform_real_distribution<double>(0, max_angle)(rng);
  return Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
}

// The rest pose with every bone turned (parents first) and the body turned and placed in
// front of the sensor.
std::vector<Eigen::Vector3d> random_pose(std::mt19937_64& rng, double bone_angle,
                                         double body_angle) {
  std::vector<Eigen::Vector3d> p = puppet::test::canonical_rest_positions();
  const std::vector<int>& parents = formats::kinect_v1().parents;
  for (int j = 1; j < kv1::Count; ++j)
    turn_below(p, parents[static_cast<std::size_t>(j)], random_turn(rng, bone_angle));
  const Eigen::Matrix3d body = random_turn(rng, body_angle);
  std::uniform_real_distribution<double> place(-500, 500);
  const Eigen::Vector3d at(place(rng), place(rng), 2500 + place(rng));
  for (Eigen::Vector3d& v : p) v = body * v + at;
  return p;
}

std::array<angle_q28_t, kUserChannelCount> run(const std::array<Vec3Mm, kUserJointCount>& frame) {
  static const auto bones = puppet::test::quantised_user_bones();
  std::array<angle_q28_t, kUserChannelCount> out{};
  UserAnglesJob job;
  job.positions = {frame.data(), frame.size()};
  job.bones = {bones.data(), bones.size()};
  job.channels = {out.data(), out.size()};
  REQUIRE(job.Run());
  return out;
}

}  // namespace

TEST_CASE("user angles: the rest pose and random poses match the trainer's") {
  puppet::test::UserAngleErrors rest;
  std::vector<Eigen::Vector3d> p = puppet::test::canonical_rest_positions();
  for (Eigen::Vector3d& v : p) v += Eigen::Vector3d(0, 0, 2500);
  rest.add(puppet::test::to_mm(p), 0);
  rest.print();
  CHECK(rest.worst() <= 1.0);

  // Bones up to 1.5 rad from rest with the body turned up to 0.6 rad (what people do), and
  // bones anywhere (up to pi) with the body turned anywhere.
  std::mt19937_64 rng(20240601);
  puppet::test::UserAngleErrors ordinary, any;
  for (int i = 0; i < 20000; ++i) ordinary.add(puppet::test::to_mm(random_pose(rng, 1.5, 0.6)), i);
  for (int i = 0; i < 20000; ++i) any.add(puppet::test::to_mm(random_pose(rng, 3.14, 3.14)), i);
  std::printf("ordinary poses:\n");
  ordinary.print();
  std::printf("any poses:\n");
  any.print();
  CHECK(ordinary.worst() <= puppet::test::kUserAngleGoalMicroDegrees);
  CHECK(any.worst() <= puppet::test::kUserAngleGoalMicroDegrees);
}

TEST_CASE("user angles: degenerate frames read as docs/fit.md defines them") {
  const auto bones = puppet::test::quantised_user_bones();
  // A lost user (every joint at one point): all zero.
  std::array<Vec3Mm, kUserJointCount> lost{};
  for (Vec3Mm& v : lost) v = {120, -40, 2300};
  for (angle_q28_t c : run(lost)) CHECK(c == 0);

  std::vector<Eigen::Vector3d> rest = puppet::test::canonical_rest_positions();
  for (Eigen::Vector3d& v : rest) v += Eigen::Vector3d(0, 0, 2500);
  puppet::test::UserAngleErrors errors;
  // A collapsed forearm (wrist on the elbow) reads 0 and passes the upper arm's frame on.
  std::mt19937_64 rng(5);
  std::vector<Eigen::Vector3d> p = rest;
  turn_below(p, kv1::ShoulderLeft, random_turn(rng, 1.0));
  const Eigen::Vector3d hand = p[kv1::HandLeft] - p[kv1::WristLeft];
  p[kv1::WristLeft] = p[kv1::ElbowLeft];
  p[kv1::HandLeft] = p[kv1::WristLeft] + hand;
  auto frame = puppet::test::to_mm(p);
  const auto collapsed = run(frame);
  for (int k = 0; k < 3; ++k) CHECK(collapsed[user_bone_first_channel(kv1::WristLeft) + k] == 0);
  errors.add(frame, 1);
  // Upside down: ShoulderCenter straight below the hips' midpoint (u = -Y exactly): the
  // lean is half a turn about -X.
  p = rest;
  Eigen::Vector3d mid = 0.5 * (p[kv1::HipLeft] + p[kv1::HipRight]);
  for (Eigen::Vector3d& v : p) v = mid + Eigen::Vector3d(1, -1, -1).asDiagonal() * (v - mid);
  frame = puppet::test::to_mm(p);
  errors.add(frame, 2);
  CHECK(std::abs(run(frame)[0]) + std::abs(run(frame)[1]) == Approx(kPiQ28).margin(2));
  // Shoulders and hips on one vertical line (no lateral span): the -X fallback.
  p = rest;
  for (int j : {kv1::ShoulderLeft, kv1::ShoulderRight, kv1::HipLeft, kv1::HipRight}) {
    p[static_cast<std::size_t>(j)].x() = p[kv1::Spine].x();
    p[static_cast<std::size_t>(j)].z() = p[kv1::Spine].z();
  }
  errors.add(puppet::test::to_mm(p), 3);
  // ShoulderCenter on the hips' midpoint (no trunk): u = +Y.
  p = rest;
  p[kv1::ShoulderCenter] = 0.5 * (p[kv1::HipLeft] + p[kv1::HipRight]);
  errors.add(puppet::test::to_mm(p), 4);
  errors.print();
  CHECK(errors.worst() <= puppet::test::kUserAngleGoalMicroDegrees);
  (void)bones;
  (void)kQ28;
}

TEST_CASE("user angles: malformed inputs are refused and nothing is written") {
  const auto bones = puppet::test::quantised_user_bones();
  auto frame = puppet::test::to_mm(puppet::test::canonical_rest_positions());
  std::array<angle_q28_t, kUserChannelCount> out{};
  out.fill(77);
  UserAnglesJob job;
  job.positions = {frame.data(), frame.size()};
  job.bones = {bones.data(), bones.size()};
  job.channels = {out.data(), out.size()};
  REQUIRE(job.Validate());
  auto refused = [&](const UserAnglesJob& bad) {
    return !bad.Validate() && !bad.Run() && out[0] == 77;
  };
  UserAnglesJob bad = job;
  bad.positions.size = 19;
  CHECK(refused(bad));
  bad = job, bad.channels.size = kUserChannelCount - 1;
  CHECK(refused(bad));
  bad = job, bad.bones.data = nullptr;
  CHECK(refused(bad));
  auto far = frame;
  far[7].y = kUserMaxCoordinateMm + 1;
  bad = job, bad.positions = {far.data(), far.size()};
  CHECK(refused(bad));
  far[7].y = -kUserMaxCoordinateMm;
  bad.positions = {far.data(), far.size()};
  CHECK(bad.Validate());  // the limit itself is allowed
  auto spoiled = [&](auto&& spoil) {
    auto table = bones;
    spoil(table[5]);
    UserAnglesJob b = job;
    b.bones = {table.data(), table.size()};
    return refused(b);
  };
  CHECK(spoiled([](UserBoneRecord& r) { r.joint = 7; }));
  CHECK(spoiled([](UserBoneRecord& r) { r.parent = r.joint; }));
  CHECK(spoiled([](UserBoneRecord& r) { r.flags = 2; }));
  CHECK(spoiled([](UserBoneRecord& r) { r.reserved = 1; }));
  CHECK(spoiled([](UserBoneRecord& r) { r.flags = 0, r.parent = 0; }));
}

TEST_CASE("user angles: only the wanted bones and the bones that carry them are computed") {
  const auto bones = puppet::test::quantised_user_bones();
  const Span<const UserBoneRecord> table = {bones.data(), bones.size()};
  const auto bit = [](int joint) { return uint32_t{1} << joint; };
  // The elbow's bone is read in the shoulder bone's frame, which hangs from the trunk.
  const uint32_t elbow = bit(kv1::ElbowLeft);
  CHECK(user_bones_computed(table, elbow) == (elbow | bit(kv1::ShoulderLeft)));
  const uint32_t hand = bit(kv1::HandRight);
  CHECK(user_bones_computed(table, hand) ==
        (hand | bit(kv1::WristRight) | bit(kv1::ElbowRight) | bit(kv1::ShoulderRight)));
  CHECK(user_bones_computed(table, 0) == 0);
  CHECK(user_bones_computed(table, ~uint32_t{0}) == kEveryUserBone);
  CHECK(user_bone_of_channel(0) == 0);
  CHECK(user_bone_of_channel(user_bone_first_channel(kv1::ElbowLeft) + 2) == elbow);

  // On random poses the computed bones' channels are the full job's, bit for bit, and the
  // others read 0.
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200; ++i) {
    const auto frame = puppet::test::to_mm(random_pose(rng, 1.5, 0.6));
    const auto all = run(frame);
    const uint32_t wanted = static_cast<uint32_t>(rng() & rng()) & kEveryUserBone;  // a few
    std::array<angle_q28_t, kUserChannelCount> some;
    some.fill(77);
    UserAnglesJob job;
    job.positions = {frame.data(), frame.size()};
    job.bones = table;
    job.channels = {some.data(), some.size()};
    job.wanted_bones = wanted;
    REQUIRE(job.Run());
    const uint32_t computed = user_bones_computed(table, wanted);
    for (size_t c = 0; c < kUserChannelCount; ++c) {
      const bool root = c < 3;
      const bool kept = root || (computed & user_bone_of_channel(c)) != 0;
      INFO("pose " << i << ", channel " << c);
      CHECK(some[c] == (kept ? all[c] : 0));
    }
  }
}
