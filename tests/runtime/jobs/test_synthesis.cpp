// SynthesisJob against a double reference: target = (rest or base) * exp(v), out =
// nlerp(base, target, w), with the joints a class owns and the zero weights copied.
#include <catch2/catch.hpp>

#include <vector>

#include "error_stats.h"
#include "jobs/synthesis_job.h"
#include "random_pose.h"

using namespace puppet::rt;
using namespace puppet::test;

namespace {

constexpr double kQ28 = 268435456.0;

struct Scene {
  std::vector<QuatQ30> base, rest, out;
  std::vector<RotVecQ28> regression;
  std::vector<SynthesisJointRecord> joints;
  std::vector<uint32_t> owned;

  SynthesisJob job() {
    SynthesisJob j;
    j.base = {base.data(), base.size()};
    j.rest = {rest.data(), rest.size()};
    j.regression = {regression.data(), regression.size()};
    j.joints = {joints.data(), joints.size()};
    j.owned = {owned.data(), owned.size()};
    j.rotations = {out.data(), out.size()};
    return j;
  }
};

Scene random_scene(std::mt19937_64& rng, size_t n) {
  Scene s;
  std::uniform_int_distribution<int> weight(0, kWeightOne);
  for (size_t j = 0; j < n; ++j) {
    s.base.push_back(to_q30(random_rotation(rng)));
    s.rest.push_back(to_q30(random_rotation(rng)));
    double v[3];
    random_turn(rng, 3.1, v);
    s.regression.push_back({static_cast<int32_t>(std::lround(v[0] * kQ28)),
                            static_cast<int32_t>(std::lround(v[1] * kQ28)),
                            static_cast<int32_t>(std::lround(v[2] * kQ28))});
    const int pick = static_cast<int>(rng() % 8);
    const weight_q15_t w = pick == 0   ? 0
                           : pick == 1 ? kWeightOne
                                       : static_cast<weight_q15_t>(weight(rng));
    s.joints.push_back({w, static_cast<uint8_t>(rng() % 3 == 0 ? kSynthesisLayered : 0), 0});
  }
  s.owned.assign((n + 31) / 32, 0);
  for (size_t j = 0; j < n; ++j) {
    if (rng() % 5 == 0) s.owned[j / 32] |= 1u << (j % 32);
  }
  s.out.assign(n, QuatQ30{});
  return s;
}

}  // namespace

TEST_CASE("synthesis blends the clip toward the regressed rotation by each joint's weight") {
  std::mt19937_64 rng(11);
  WorstError blended{"SynthesisJob against double nlerp(base, frame * exp(v), w) (micro-degrees)"};
  long long copies = 0;
  for (int scene = 0; scene < 400; ++scene) {
    Scene s = random_scene(rng, 70);
    REQUIRE(s.job().Run());
    for (size_t j = 0; j < s.joints.size(); ++j) {
      const bool owned = (s.owned[j / 32] >> (j % 32)) & 1u;
      const SynthesisJointRecord& r = s.joints[j];
      if (owned || r.weight == 0) {
        CHECK((s.out[j].w == s.base[j].w && s.out[j].x == s.base[j].x &&
               s.out[j].y == s.base[j].y && s.out[j].z == s.base[j].z));
        ++copies;
        continue;
      }
      const DQuat base = from_q30(s.base[j]);
      const DQuat frame = (r.flags & kSynthesisLayered) ? base : from_q30(s.rest[j]);
      const RotVecQ28 v = s.regression[j];
      const DQuat target = frame * exp_rotvec(v.x / kQ28, v.y / kQ28, v.z / kQ28);
      const DQuat expected = nlerp(base, target, r.weight / 32768.0);
      blended.add(angle_between(from_q30(s.out[j]), expected) * kRadToDeg * 1e6,
                  {scene, static_cast<long long>(j), r.weight});
    }
  }
  blended.print();
  std::printf("[measured] %lld owned or zero-weight joints copied exactly\n", copies);
  CHECK(copies > 1000);
  CHECK(blended.worst() <= 2.0);
}

TEST_CASE("synthesis without a mask owns nothing; in place over base works") {
  std::mt19937_64 rng(12);
  Scene s = random_scene(rng, 5);
  for (SynthesisJointRecord& r : s.joints) r.weight = kWeightOne, r.flags = 0;
  s.owned.clear();
  // Weight 1, not layered: the output is rest * exp(v) whatever the base.
  std::vector<QuatQ30> expected(5);
  REQUIRE(s.job().Run());
  expected = s.out;
  SynthesisJob in_place = s.job();
  in_place.rotations = {s.base.data(), s.base.size()};
  REQUIRE(in_place.Run());
  for (size_t j = 0; j < 5; ++j) {
    CHECK(s.base[j].w == expected[j].w);
    CHECK(s.base[j].z == expected[j].z);
    const RotVecQ28 v = s.regression[j];
    const DQuat target = from_q30(s.rest[j]) * exp_rotvec(v.x / kQ28, v.y / kQ28, v.z / kQ28);
    CHECK(angle_between(from_q30(expected[j]), target) < 1e-8);
  }
}

TEST_CASE("synthesis refuses mismatched spans and malformed records") {
  std::mt19937_64 rng(13);
  Scene s = random_scene(rng, 40);
  REQUIRE(s.job().Validate());
  auto refused = [](const SynthesisJob& j) { return !j.Validate() && !j.Run(); };
  SynthesisJob bad = s.job();
  bad.rest.size = 39;
  CHECK(refused(bad));
  bad = s.job(), bad.rotations.size = 41;
  CHECK(refused(bad));
  bad = s.job(), bad.owned.size = 1;  // 40 joints need two words
  CHECK(refused(bad));
  bad = s.job(), bad.regression.data = nullptr;
  CHECK(refused(bad));
  s.joints[3].weight = kWeightOne + 1;
  CHECK(refused(s.job()));
  s.joints[3].weight = 0, s.joints[3].flags = 2;
  CHECK(refused(s.job()));
  s.joints[3].flags = 0, s.joints[3].reserved = 1;
  CHECK(refused(s.job()));
  s.joints[3].reserved = 0;
  CHECK(s.job().Validate());
}
