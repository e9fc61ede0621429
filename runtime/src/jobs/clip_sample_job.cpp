#include "jobs/clip_sample_job.h"

#include "fixed/bits.h"
#include "fixed/quat.h"
#include "fixed/reciprocal.h"
#include "jobs/positions.h"

namespace puppet::rt {

namespace {

// Where a time falls: between key `frame` and key `frame + 1`, at t (q30, [0, 1]).
struct ClipPosition {
  uint32_t frame;
  q30_t t;
};

ClipPosition clip_position(const ClipHeaderRecord& clip, q16_16_t time) {
  const uint32_t span = uint32_t{clip.frame_count} - 1;  // frames between the first and last key
  if (span == 0) return {0, 0};
  const int64_t position = int64_t{time} * clip.fps;  // frames in Q32, within 2^62
  const int64_t whole = shift_right_floor(position, 32);
  const uint64_t fraction = static_cast<uint64_t>(position - whole * (int64_t{1} << 32));
  q30_t t = static_cast<q30_t>((fraction + 2) >> 2);  // Q32 -> q30, rounded: at most 1.0
  if ((clip.flags & kClipLoop) != 0) {
    // whole modulo span, taken on the magnitude (|whole| <= 2^30) and reflected for negatives.
    const uint64_t m = whole < 0 ? static_cast<uint64_t>(-whole) : static_cast<uint64_t>(whole);
    uint64_t r = m - uint64_t{divide_floor(m, span)} * span;
    if (whole < 0 && r != 0) r = span - r;
    return {static_cast<uint32_t>(r), t};
  }
  if (whole < 0) return {0, 0};
  if (whole >= span) return {span - 1, kQ30One};
  return {static_cast<uint32_t>(whole), t};
}

QuatQ30 widen(const ClipKeyRecord& k) {
  constexpr int32_t kQ15ToQ30 = 1 << 15;
  return {k.w * kQ15ToQ30, k.x * kQ15ToQ30, k.y * kQ15ToQ30, k.z * kQ15ToQ30};
}

}  // namespace

q16_16_t clip_duration(const ClipHeaderRecord& clip) {
  if (clip.frame_count < 2 || clip.fps <= 0) return 0;
  const uint64_t frames_q32 = uint64_t{clip.frame_count - 1u} << 32;
  const uint32_t seconds = divide_rounded(frames_q32, static_cast<uint32_t>(clip.fps));
  return seconds > INT32_MAX ? INT32_MAX : static_cast<q16_16_t>(seconds);
}

bool ClipSampleJob::Validate() const {
  if (clip == nullptr || !keys.usable() || !translations.usable() || !rotations.usable()) {
    return false;
  }
  const ClipHeaderRecord& c = *clip;
  if (c.frame_count == 0 || c.joint_count == 0 || c.fps <= 0) return false;
  if ((c.flags & ~kClipLoop) != 0 || c.reserved[0] != 0 || c.reserved[1] != 0 ||
      c.reserved[2] != 0) {
    return false;
  }
  return keys.size == size_t{c.frame_count} * c.joint_count && translations.size == c.frame_count &&
         rotations.size >= c.joint_count;
}

bool ClipSampleJob::Run() const {
  if (!Validate()) return false;
  const ClipPosition at = clip_position(*clip, time);
  const size_t joints = clip->joint_count;
  const size_t next = clip->frame_count > 1 ? at.frame + 1u : at.frame;
  const ClipKeyRecord* a = keys.data + at.frame * joints;
  const ClipKeyRecord* b = keys.data + next * joints;
  for (size_t j = 0; j < joints; ++j) rotations[j] = quat_nlerp(widen(a[j]), widen(b[j]), at.t);
  if (translation != nullptr) {
    *translation = lerp_mm(translations[at.frame], translations[next], at.t);
  }
  return true;
}

}  // namespace puppet::rt
