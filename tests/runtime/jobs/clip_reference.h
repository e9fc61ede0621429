// What the clip sampler's tests share: the model writer's quantisation rule for clip keys
// (jobs/clip_sample_job.h) in double, so the tests build clips the way the writer will; a clip
// held as the model stores it, with a runner for the job; and the reference's position.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "double_quat.h"
#include "jobs/clip_sample_job.h"

namespace puppet::test {

inline rt::ClipKeyRecord quantise_key(DQuat q) {
  q = normalized(q);
  if (q.w < 0) q = scaled(q, -1);
  auto c = [](double v) {
    const long r = std::lround(v * 32768);  // halves away from zero
    return static_cast<int16_t>(std::clamp(r, -32767L, 32767L));
  };
  return {c(q.w), c(q.x), c(q.y), c(q.z)};
}

// The key's value, and its value normalised (the rotation it stands for).
inline DQuat widened_key(const rt::ClipKeyRecord& k) {
  return {k.w / 32768.0, k.x / 32768.0, k.y / 32768.0, k.z / 32768.0};
}
inline DQuat dequantise_key(const rt::ClipKeyRecord& k) {
  return normalized(widened_key(k));
}

// Where a time (seconds, Q16.16) falls in a clip, in frames, as long double (exact: the
// product of two int32 values has at most 62 bits): loop wraps modulo the span, clamp
// clamps to it.
inline long double clip_frame_position(const rt::ClipHeaderRecord& clip, int32_t time) {
  const long double span = clip.frame_count - 1;
  if (span == 0) return 0;
  long double pos = static_cast<long double>(time) * clip.fps / 4294967296.0L;
  if (clip.flags & rt::kClipLoop) {
    pos = std::fmod(pos, span);
    if (pos < 0) pos += span;
  } else {
    pos = std::clamp(pos, 0.0L, span);
  }
  return pos;
}

// The keys either side of a position (f in [0, N - 2]) and the fraction between them.
inline std::pair<std::size_t, double> key_pair(const rt::ClipHeaderRecord& clip, long double pos) {
  std::size_t f = static_cast<std::size_t>(pos);
  if (f + 1 >= clip.frame_count) f = clip.frame_count - 2u;
  return {f, static_cast<double>(pos - f)};
}

// A clip as the model stores it.
struct StoredClip {
  rt::ClipHeaderRecord header{};
  std::vector<rt::ClipKeyRecord> keys;   // frame-major
  std::vector<rt::Vec3Mm> translations;  // one per frame

  // ClipSampleJob at `time` into `rotations` (resized to the joint count); false if refused.
  bool sample(int32_t time, std::vector<rt::QuatQ30>& rotations, rt::Vec3Mm* translation) const {
    rotations.assign(header.joint_count, rt::QuatQ30{});
    rt::ClipSampleJob job;
    job.clip = &header;
    job.keys = {keys.data(), keys.size()};
    job.translations = {translations.data(), translations.size()};
    job.time = time;
    job.rotations = {rotations.data(), rotations.size()};
    job.translation = translation;
    return job.Run();
  }
};

}  // namespace puppet::test
