// BlendJob (cross-fade) and StepLimitJob (the per-frame cap on motion) against double
// references: nlerp and lerp for the fade; slerp by the capped angle and the straight-line
// step for the limit, and the ease back to a pose at constant speed.
#include <catch2/catch.hpp>

#include <vector>

#include "error_stats.h"
#include "jobs/blend_job.h"
#include "jobs/step_limit_job.h"
#include "random_pose.h"

using namespace puppet::rt;
using namespace puppet::test;

namespace {

constexpr double kQ28 = 268435456.0;

bool same(QuatQ30 a, QuatQ30 b) {
  return a.w == b.w && a.x == b.x && a.y == b.y && a.z == b.z;
}

Vec3Mm random_mm(std::mt19937_64& rng, int32_t reach) {
  std::uniform_int_distribution<int32_t> d(-reach, reach);
  return {d(rng), d(rng), d(rng)};
}

}  // namespace

TEST_CASE("the cross-fade is nlerp of the rotations and lerp of the translations") {
  std::mt19937_64 rng(21);
  WorstError rotation{"BlendJob against double nlerp (micro-degrees)"};
  WorstError translation{"BlendJob translations against double lerp (mm)"};
  const size_t n = 30;
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<QuatQ30> a(n), b(n), out(n);
    for (size_t j = 0; j < n; ++j)
      a[j] = to_q30(random_rotation(rng)), b[j] = to_q30(random_rotation(rng));
    const Vec3Mm ta = random_mm(rng, 1 << 30), tb = random_mm(rng, 1 << 30);
    Vec3Mm tout{};
    BlendJob job;
    job.from = {a.data(), n}, job.to = {b.data(), n}, job.rotations = {out.data(), n};
    job.from_translations = {&ta, 1}, job.to_translations = {&tb, 1}, job.translations = {&tout, 1};
    job.weight = static_cast<weight_q15_t>(trial % 3 == 0 ? rng() % 64 : rng() % (kWeightOne + 1));
    REQUIRE(job.Run());
    const double t = job.weight / 32768.0;
    for (size_t j = 0; j < n; ++j) {
      rotation.add(angle_between(from_q30(out[j]), nlerp(from_q30(a[j]), from_q30(b[j]), t)) *
                       kRadToDeg * 1e6,
                   {trial, static_cast<long long>(j), job.weight});
    }
    translation.add(tout.x - (ta.x + (double(tb.x) - ta.x) * t), {trial, job.weight});
    translation.add(tout.z - (ta.z + (double(tb.z) - ta.z) * t), {trial, job.weight});
    // The ends copy exactly.
    if (trial < 2) {
      job.weight = trial == 0 ? 0 : kWeightOne;
      REQUIRE(job.Run());
      const std::vector<QuatQ30>& end = trial == 0 ? a : b;
      for (size_t j = 0; j < n; ++j) CHECK(same(out[j], end[j]));
      CHECK(tout.y == (trial == 0 ? ta.y : tb.y));
    }
  }
  rotation.print();
  translation.print();
  CHECK(rotation.worst() <= 2.0);
  CHECK(translation.worst() <= 0.5 + 1e-9);
  BlendJob bad;
  QuatQ30 q[2] = {kQuatIdentity, kQuatIdentity};
  bad.from = {q, 2}, bad.to = {q, 1}, bad.rotations = {q, 2};
  CHECK(!bad.Validate());
  bad.to = {q, 2}, bad.weight = kWeightOne + 1;
  CHECK(!bad.Validate());
  bad.weight = kWeightOne;
  CHECK(bad.Run());
}

TEST_CASE("the step limit moves each rotation by at most the step, along the shorter arc") {
  std::mt19937_64 rng(22);
  WorstError capped{"StepLimitJob against double slerp by the capped angle (micro-degrees)"};
  WorstError moved{"StepLimitJob: angle moved beyond the cap (micro-degrees)"};
  WorstError translation{"StepLimitJob translations against the double straight-line step (mm)"};
  long long exact = 0;
  for (int trial = 0; trial < 50000; ++trial) {
    const DQuat prev = random_rotation(rng);
    const DQuat target = prev * random_turn(rng, 3.1);
    QuatQ30 p = to_q30(prev), t = to_q30(target), out{};
    const double max_step = std::uniform_real_distribution<double>(0, trial % 2 ? 0.1 : 3.2)(rng);
    const Vec3Mm tp = random_mm(rng, 5000), tt = random_mm(rng, 5000);
    Vec3Mm tout{};
    StepLimitJob job;
    job.previous = {&p, 1}, job.target = {&t, 1}, job.rotations = {&out, 1};
    job.max_step = static_cast<angle_q28_t>(std::lround(max_step * kQ28));
    job.previous_translations = {&tp, 1}, job.target_translations = {&tt, 1};
    job.translations = {&tout, 1};
    job.max_step_mm = static_cast<mm_t>(rng() % 3000);
    REQUIRE(job.Run());
    const DQuat dp = from_q30(p), dt = from_q30(t);
    const double angle = angle_between(dp, dt), step = job.max_step / kQ28;
    const DQuat expected = angle <= step ? dt : slerp(dp, dt, step / angle);
    if (angle <= step - 1e-8) {
      CHECK(same(out, t));
      ++exact;
    } else if (angle > step + 1e-8) {
      capped.add(angle_between(from_q30(out), expected) * kRadToDeg * 1e6, {trial});
      moved.add(std::max(0.0, angle_between(dp, from_q30(out)) - step) * kRadToDeg * 1e6, {trial});
    }
    const double d[3] = {double(tt.x) - tp.x, double(tt.y) - tp.y, double(tt.z) - tp.z};
    const double length = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    const double f = length <= job.max_step_mm ? 1 : job.max_step_mm / length;
    translation.add(tout.x - (tp.x + d[0] * f), {trial});
    translation.add(tout.y - (tp.y + d[1] * f), {trial});
  }
  capped.print();
  moved.print();
  translation.print();
  std::printf("[measured] %lld rotations within the step copied their target exactly\n", exact);
  CHECK(capped.worst() <= 2.0);
  CHECK(moved.worst() <= 1.0);
  CHECK(translation.worst() <= 1.0);
}

TEST_CASE("the step limit eases back to a pose at constant speed and then holds it") {
  // A lost user: the pose eases from far away back to the base pose, in place (output over
  // previous), at most the step per frame, and lands on it exactly.
  std::mt19937_64 rng(23);
  std::vector<QuatQ30> pose(8), base(8);
  for (size_t j = 0; j < 8; ++j)
    base[j] = to_q30(random_rotation(rng)), pose[j] = to_q30(random_rotation(rng));
  Vec3Mm position{3000, -200, 900}, home{0, 0, 0};
  const double step = 0.05;
  StepLimitJob job;
  job.previous = {pose.data(), 8}, job.target = {base.data(), 8}, job.rotations = {pose.data(), 8};
  job.previous_translations = {&position, 1}, job.target_translations = {&home, 1};
  job.translations = {&position, 1};
  job.max_step = static_cast<angle_q28_t>(std::lround(step * kQ28));
  job.max_step_mm = 40;
  double worst_step = 0;
  int frames = 0;
  for (; frames < 200; ++frames) {
    const std::vector<QuatQ30> before = pose;
    REQUIRE(job.Run());
    for (size_t j = 0; j < 8; ++j)
      worst_step = std::max(worst_step, angle_between(from_q30(before[j]), from_q30(pose[j])));
    bool home_reached = position.x == 0 && position.y == 0 && position.z == 0;
    for (size_t j = 0; j < 8; ++j) home_reached = home_reached && same(pose[j], base[j]);
    if (home_reached) break;
  }
  std::printf("[measured] ease back: %d frames, largest step %.9f rad (cap %.2f)\n", frames + 1,
              worst_step, step);
  CHECK(frames < 80);  // pi / 0.05 = 63 frames at most for the rotations, 79 for 3.1 m
  CHECK(worst_step <= step + 1e-8);
  StepLimitJob bad = job;
  bad.max_step = -1;
  CHECK(!bad.Validate());
  bad = job, bad.target.size = 7;
  CHECK(!bad.Validate());
  Vec3Mm far{kStepLimitMaxCoordinateMm + 1, 0, 0};
  bad = job, bad.target_translations = {&far, 1};
  CHECK(!bad.Validate());
}
