// Bit-exactness across targets: every job run on a fixed set of inputs, its outputs hashed.
// The inputs come from raw mt19937_64 words (a sequence the standard defines) and the
// runtime's own integer functions, so a build for any target that computes one bit
// differently fails here. The recorded hash is the x86-64 result (GCC 12 and Clang 14 give
// it); a deliberate change of results must record the new hash (printed below) and say why
// in its commit.
#include <catch2/catch.hpp>

#include <cstdio>
#include <random>
#include <vector>

#include "fixed/quat.h"
#include "fixed/vec3.h"
#include "jobs/blend_job.h"
#include "jobs/clip_sample_job.h"
#include "jobs/regression_job.h"
#include "jobs/step_limit_job.h"
#include "jobs/synthesis_job.h"
#include "jobs/user_angles_job.h"

using namespace puppet::rt;

namespace {

class Fnv1a {
 public:
  void add(int32_t v) {
    const uint32_t u = static_cast<uint32_t>(v);
    for (int i = 0; i < 4; ++i) state_ = (state_ ^ ((u >> (8 * i)) & 0xFFu)) * 0x100000001B3u;
  }
  void add(QuatQ30 q) { add(q.w), add(q.x), add(q.y), add(q.z); }
  void add(Vec3Mm v) { add(v.x), add(v.y), add(v.z); }
  uint64_t value() const { return state_; }

 private:
  uint64_t state_ = 0xCBF29CE484222325u;
};

// Integers in [-2^(bits-1), 2^(bits-1)) from the top of a raw word (no division).
int32_t draw(std::mt19937_64& rng, int bits) {
  return static_cast<int32_t>(static_cast<int64_t>(rng() >> (64 - bits)) -
                              (int64_t{1} << (bits - 1)));
}

Vec3Q30 unit3(std::mt19937_64& rng) {
  return normalize_q30({draw(rng, 31), draw(rng, 31), draw(rng, 31)}).v;
}

QuatQ30 unit4(std::mt19937_64& rng) {
  return quat_normalize({draw(rng, 31), draw(rng, 31), draw(rng, 31), draw(rng, 31)}).q;
}

void user_angles(std::mt19937_64& rng, Fnv1a& h) {
  static constexpr uint8_t kParents[kUserJointCount] = {0, 0,  1, 2,  2,  4,  5, 6,  2,  8,
                                                        9, 10, 0, 12, 13, 14, 0, 16, 17, 18};
  UserBoneRecord bones[kUserBoneCount] = {};
  for (size_t i = 0; i < kUserBoneCount; ++i) {
    UserBoneRecord& b = bones[i];
    b.r = unit3(rng);
    b.a = normalize_q30(cross_q30(b.r, unit3(rng))).v;
    b.b = cross_q30(b.r, b.a);
    b.joint = static_cast<uint8_t>(i + 1);
    b.parent = kParents[i + 1];
    b.flags = b.parent <= 2 ? kUserBoneTorsoParent : 0;
  }
  for (int frame = 0; frame < 2000; ++frame) {
    Vec3Mm p[kUserJointCount];
    // Mostly a body's spread (+-2 m), sometimes collapsed joints (a spread of 2 mm).
    const int bits = frame % 10 == 0 ? 2 : 13;
    for (Vec3Mm& v : p) v = {draw(rng, bits), draw(rng, bits), 2500 + draw(rng, bits)};
    angle_q28_t out[kUserChannelCount];
    UserAnglesJob job;
    job.positions = {p, kUserJointCount};
    job.bones = {bones, kUserBoneCount};
    job.channels = {out, kUserChannelCount};
    REQUIRE(job.Run());
    for (angle_q28_t c : out) h.add(c);
  }
}

void regression(std::mt19937_64& rng, Fnv1a& h) {
  for (int n = 0; n < 20000; ++n) {
    RegressionChannelRecord r{};
    r.form = static_cast<uint8_t>(1 + n % 4);
    const int used = r.form == 1 ? 1 : r.form;
    for (int i = 0; i < used; ++i) r.params[i] = draw(rng, 28);
    if (used >= 3 && r.params[1] <= 0) r.params[1] = 1 - r.params[1];
    const angle_q28_t p_u = draw(rng, 31);
    RotVecQ28 out[2];
    r.joint = static_cast<uint16_t>(n % 2), r.axis = static_cast<uint8_t>(n % 3);
    RegressionJob job;
    job.user_channels = {&p_u, 1};
    job.channels = {&r, 1};
    job.joints = {out, 2};
    REQUIRE(job.Run());
    for (const RotVecQ28& v : out) h.add(v.x), h.add(v.y), h.add(v.z);
  }
}

void clip(std::mt19937_64& rng, Fnv1a& h) {
  ClipHeaderRecord header = {
      17, 6, static_cast<int32_t>(24 << 16) + draw(rng, 12), kClipLoop, {0, 0, 0}};
  std::vector<ClipKeyRecord> keys(17 * 6);
  for (ClipKeyRecord& k : keys) {
    k = {static_cast<q15_t>(draw(rng, 16)), static_cast<q15_t>(draw(rng, 16)),
         static_cast<q15_t>(draw(rng, 16)), static_cast<q15_t>(draw(rng, 16))};
  }
  std::vector<Vec3Mm> translations(17);
  for (Vec3Mm& t : translations) t = {draw(rng, 20), draw(rng, 20), draw(rng, 20)};
  for (int n = 0; n < 4000; ++n) {
    header.flags = n % 2 ? kClipLoop : 0;
    QuatQ30 out[6];
    Vec3Mm translation{};
    ClipSampleJob job;
    job.clip = &header;
    job.keys = {keys.data(), keys.size()};
    job.translations = {translations.data(), translations.size()};
    job.time = draw(rng, 20);
    job.rotations = {out, 6};
    job.translation = &translation;
    REQUIRE(job.Run());
    for (const QuatQ30& q : out) h.add(q);
    h.add(translation);
  }
  h.add(clip_duration(header));
}

void poses(std::mt19937_64& rng, Fnv1a& h) {
  constexpr size_t n = 40;
  QuatQ30 a[n], b[n], c[n], out[n];
  RotVecQ28 v[n];
  SynthesisJointRecord records[n];
  Vec3Mm ta = {draw(rng, 24), draw(rng, 24), draw(rng, 24)}, tb = {draw(rng, 24), 0, draw(rng, 24)};
  for (int round = 0; round < 200; ++round) {
    for (size_t j = 0; j < n; ++j) {
      a[j] = unit4(rng), b[j] = unit4(rng), c[j] = unit4(rng);
      v[j] = {draw(rng, 30), draw(rng, 30), draw(rng, 30)};
      records[j] = {static_cast<weight_q15_t>(rng() >> 48 & 0x7FFF), static_cast<uint8_t>(j % 2),
                    0};
    }
    const uint32_t owned[2] = {static_cast<uint32_t>(rng()), static_cast<uint32_t>(rng())};
    SynthesisJob synthesis;
    synthesis.base = {a, n}, synthesis.rest = {b, n}, synthesis.regression = {v, n};
    synthesis.joints = {records, n}, synthesis.owned = {owned, 2}, synthesis.rotations = {out, n};
    REQUIRE(synthesis.Run());
    BlendJob blend;
    blend.from = {out, n}, blend.to = {c, n}, blend.rotations = {out, n};
    blend.from_translations = {&ta, 1}, blend.to_translations = {&tb, 1},
    blend.translations = {&ta, 1};
    blend.weight = static_cast<weight_q15_t>(rng() >> 48 & 0x7FFF);
    REQUIRE(blend.Run());
    StepLimitJob limit;
    limit.previous = {a, n}, limit.target = {out, n}, limit.rotations = {out, n};
    limit.max_step = static_cast<angle_q28_t>(rng() >> 36);  // [0, 2^28)
    limit.previous_translations = {&tb, 1}, limit.target_translations = {&ta, 1};
    limit.translations = {&tb, 1};
    limit.max_step_mm = static_cast<mm_t>(rng() >> 49);  // [0, 2^15)
    REQUIRE(limit.Run());
    for (const QuatQ30& q : out) h.add(q);
    h.add(ta), h.add(tb);
  }
}

}  // namespace

TEST_CASE("every job gives the recorded bits") {
  std::mt19937_64 rng(0x6a6f6273u);  // "jobs"
  Fnv1a h;
  user_angles(rng, h);
  regression(rng, h);
  clip(rng, h);
  poses(rng, h);
  std::printf("[measured] golden hash of every job's outputs: 0x%016llx\n",
              static_cast<unsigned long long>(h.value()));
  CHECK(h.value() == 0x75af11aefdc47eadu);
}
