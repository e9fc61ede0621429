// ClipSampleJob against double references on a synthetic clip (random smooth rotations and
// root path): nlerp of the same quantised keys (the sampler's own error) and slerp of the
// unquantised keys (with the quantisation), at random times before, inside and after the
// clip, for a looping and a clamped clip. The real clip (the Husky's walk) is in
// test_clip_realdata.cpp.
#include <catch2/catch.hpp>

#include <random>
#include <vector>

#include "clip_reference.h"
#include "error_stats.h"

using namespace puppet::rt;
using namespace puppet::test;

namespace {

struct SyntheticClip : StoredClip {
  std::vector<DQuat> exact;  // the unquantised keys, frame-major
};

// Each joint turns up to `step` rad per frame about a slowly wandering axis.
SyntheticClip make_clip(int frames, int joints, double step, bool loop, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> normal;
  SyntheticClip clip;
  clip.header.frame_count = static_cast<uint16_t>(frames);
  clip.header.joint_count = static_cast<uint16_t>(joints);
  clip.header.fps = 30 << 16;
  clip.header.flags = loop ? kClipLoop : 0;
  std::vector<DQuat> current(static_cast<size_t>(joints));
  for (DQuat& q : current) q = normalized({normal(rng), normal(rng), normal(rng), normal(rng)});
  double x = 0, z = 0;
  for (int f = 0; f < frames; ++f) {
    for (int j = 0; j < joints; ++j) {
      DQuat& q = current[static_cast<size_t>(j)];
      if (f > 0)
        q = normalized(q * exp_rotvec(step * normal(rng), step * normal(rng), step * normal(rng)));
      clip.exact.push_back(q);
      clip.keys.push_back(quantise_key(q));
    }
    x += 40 * normal(rng), z += 40 * normal(rng);
    clip.translations.push_back(
        {static_cast<int32_t>(std::lround(x)), 900, static_cast<int32_t>(std::lround(z))});
  }
  return clip;
}

struct SampleErrors {
  WorstError own{"ClipSampleJob against double nlerp of the same keys (micro-degrees)"};
  WorstError total{"ClipSampleJob against double slerp of the unquantised keys (degrees)"};
  WorstError translation{"root translation against double lerp (mm)"};
  void print() const {
    own.print();
    total.print();
    translation.print();
  }
};

void sample(const SyntheticClip& clip, int32_t time, SampleErrors& errors) {
  const size_t joints = clip.header.joint_count;
  std::vector<QuatQ30> out;
  Vec3Mm translation{};
  REQUIRE(clip.sample(time, out, &translation));
  const auto [f, t] = key_pair(clip.header, clip_frame_position(clip.header, time));
  for (size_t j = 0; j < joints; ++j) {
    // The keys as stored (not renormalised: the sampler blends them as they are).
    const DQuat a = widened_key(clip.keys[f * joints + j]);
    const DQuat b = widened_key(clip.keys[(f + 1) * joints + j]);
    const DQuat got = from_q30(out[j]);
    errors.own.add(angle_between(got, nlerp(a, b, t)) * kRadToDeg * 1e6,
                   {time, static_cast<long long>(j)});
    const DQuat s = slerp(clip.exact[f * joints + j], clip.exact[(f + 1) * joints + j], t);
    errors.total.add(angle_between(got, s) * kRadToDeg, {time, static_cast<long long>(j)});
    CHECK(std::fabs(std::sqrt(dot(got, got)) - 1) < 4e-9);
  }
  const Vec3Mm ta = clip.translations[f], tb = clip.translations[f + 1];
  const double ref[3] = {ta.x + (tb.x - ta.x) * t, ta.y + (tb.y - ta.y) * t,
                         ta.z + (tb.z - ta.z) * t};
  const int32_t got[3] = {translation.x, translation.y, translation.z};
  for (int i = 0; i < 3; ++i) errors.translation.add(got[i] - ref[i], {time, i});
}

}  // namespace

TEST_CASE("clip sampling matches nlerp and slerp of the keys at any time") {
  for (bool loop : {true, false}) {
    // About 0.05 rad per frame per joint (90 degrees per second at 30 fps).
    const SyntheticClip clip = make_clip(60, 12, 0.03, loop, loop ? 1 : 2);
    const int32_t duration = clip_duration(clip.header);
    CHECK(duration == static_cast<int32_t>(std::lround(59.0 / 30 * 65536)));
    std::mt19937_64 rng(3);
    SampleErrors errors;
    // Every key exactly, then random times from two spans before to two after.
    for (int f = 0; f < 60; ++f)
      sample(clip, static_cast<int32_t>(std::lround(f / 30.0 * 65536)), errors);
    std::uniform_int_distribution<int32_t> any(-2 * duration, 3 * duration);
    for (int i = 0; i < 20000; ++i) sample(clip, any(rng), errors);
    std::printf("%s clip:\n", loop ? "looping" : "clamped");
    errors.print();
    CHECK(errors.own.worst() <= 2.0);
    CHECK(errors.total.worst() <= 0.01);
    CHECK(errors.translation.worst() <= 0.5 + 1e-9);  // one rounding to mm
  }
}

TEST_CASE("clip sampling: loop wraps, clamp holds the ends, one key is a still pose") {
  SyntheticClip clip = make_clip(10, 2, 0.1, true, 4);
  const int32_t duration = clip_duration(clip.header);
  auto run = [&](int32_t time) {
    std::vector<QuatQ30> out;
    Vec3Mm translation{};
    REQUIRE(clip.sample(time, out, &translation));
    return std::make_pair(out[1], translation);
  };
  // 9 frames at 30 fps = 0.3 s = 19660.8 units: loop times one span apart agree to the
  // fraction of a frame the rounded duration leaves (0.2 units of Q16.16).
  const auto a = run(5000), b = run(5000 + duration), c = run(5000 - duration);
  CHECK(angle_between(from_q30(a.first), from_q30(b.first)) * kRadToDeg < 0.01);
  CHECK(angle_between(from_q30(a.first), from_q30(c.first)) * kRadToDeg < 0.01);
  clip.header.flags = 0;
  const auto end = run(duration * 4), start = run(-duration);
  CHECK(angle_between(from_q30(end.first), dequantise_key(clip.keys[9 * 2 + 1])) < 1e-8);
  CHECK(angle_between(from_q30(start.first), dequantise_key(clip.keys[1])) < 1e-8);
  CHECK(end.second.x == clip.translations[9].x);
  CHECK(start.second.z == clip.translations[0].z);
  // A single key: the same pose at every time.
  SyntheticClip still = make_clip(1, 2, 0, true, 5);
  CHECK(clip_duration(still.header) == 0);
  clip = still;
  CHECK(angle_between(from_q30(run(123456).first), dequantise_key(still.keys[1])) < 1e-8);
  CHECK(run(-99).second.x == still.translations[0].x);
}

TEST_CASE("clip sampling refuses a malformed clip and writes nothing") {
  SyntheticClip clip = make_clip(5, 3, 0.1, false, 6);
  std::vector<QuatQ30> out(3, QuatQ30{7, 7, 7, 7});
  ClipSampleJob job;
  job.clip = &clip.header;
  job.keys = {clip.keys.data(), clip.keys.size()};
  job.translations = {clip.translations.data(), clip.translations.size()};
  job.rotations = {out.data(), out.size()};
  REQUIRE(job.Validate());
  job.translation = nullptr;  // optional
  REQUIRE(job.Validate());
  auto refused = [&](const ClipSampleJob& bad) {
    return !bad.Validate() && !bad.Run() && out[0].w == 7;
  };
  ClipSampleJob bad = job;
  bad.keys.size -= 1;
  CHECK(refused(bad));
  bad = job, bad.translations.size = 4;
  CHECK(refused(bad));
  bad = job, bad.rotations.size = 2;
  CHECK(refused(bad));
  bad = job, bad.clip = nullptr;
  CHECK(refused(bad));
  for (auto spoil :
       {+[](ClipHeaderRecord& h) { h.fps = 0; }, +[](ClipHeaderRecord& h) { h.flags = 2; },
        +[](ClipHeaderRecord& h) { h.reserved[2] = 1; },
        +[](ClipHeaderRecord& h) { h.joint_count = 0; }}) {
    ClipHeaderRecord header = clip.header;
    spoil(header);
    bad = job, bad.clip = &header;
    CHECK(refused(bad));
  }
}
