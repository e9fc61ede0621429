#include "tracker/skeleton_job.h"

#include "fixed/bits.h"
#include "fixed/vec3.h"
#include "tracker/tracker_math.h"

namespace puppet::rt::tracker {
namespace {

constexpr uint16_t kUnseenCap = 1000;  // frames: far beyond any step that still matters

Vec3Mm minus(const Vec3Mm& a, const Vec3Mm& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}

// from + d * length / |d| (|d| = d_length > 0), each component rounded.
Vec3Mm along(const Vec3Mm& from, const Vec3Mm& d, uint32_t d_length, uint32_t length) {
  return {from.x + divide_signed_rounded(int64_t{d.x} * length, d_length),
          from.y + divide_signed_rounded(int64_t{d.y} * length, d_length),
          from.z + divide_signed_rounded(int64_t{d.z} * length, d_length)};
}

// from + (to - from) * weight / 2^15, rounded.
Vec3Mm blend(const Vec3Mm& from, const Vec3Mm& to, uint32_t weight_q15) {
  const Vec3Mm d = minus(to, from);
  return {from.x + static_cast<int32_t>(shift_right_round(int64_t{d.x} * weight_q15, 15)),
          from.y + static_cast<int32_t>(shift_right_round(int64_t{d.y} * weight_q15, 15)),
          from.z + static_cast<int32_t>(shift_right_round(int64_t{d.z} * weight_q15, 15))};
}

struct Bounds {
  uint32_t lo, hi;
};

// The lengths the bone to joint j may have now.
Bounds bone_bounds(const SkeletonJob& job, uint32_t j) {
  const TrackerJoint& r = job.joints[j];
  Bounds b = {r.bone_min_mm, r.bone_max_mm};
  if (job.state->bone_frames[j] < kBoneWarmup) return b;
  // The measured length lies within [min, max] (only such lengths are measured), so the
  // tolerance band around it meets the bounds.
  const uint32_t measured = (static_cast<uint32_t>(job.state->bone_q4[j]) + 8) >> 4;
  const uint32_t tolerance = (measured * job.settings->bone_tolerance_q15) >> 15;
  if (measured > tolerance && measured - tolerance > b.lo) b.lo = measured - tolerance;
  if (measured + tolerance < b.hi) b.hi = measured + tolerance;
  return b;
}

void measure_bone(SkeletonState& s, const TrackerJoint& r, uint32_t j, const Vec3Mm& joint,
                  const Vec3Mm& parent) {
  const uint32_t length = length_mm(minus(joint, parent));
  if (length < r.bone_min_mm || length > r.bone_max_mm) return;
  if (s.bone_frames[j] < kBoneWindow) ++s.bone_frames[j];
  const int64_t change = int64_t{length} * 16 - s.bone_q4[j];
  s.bone_q4[j] += divide_signed_rounded(change, s.bone_frames[j]);  // stays in [16 min, 16 max]
}

// The weight the filter gives this frame's place (q15): smoothing for no move, rising
// linearly to 1 at a move of twice the bandwidth.
uint32_t filter_weight(const SkeletonJob& job, uint32_t j, uint32_t move) {
  const uint32_t smoothing = job.settings->smoothing_q15;
  const uint32_t full = 2u * job.joints[j].bandwidth_mm;
  if (move >= full) return 32768;
  return smoothing + divide_floor(uint64_t{32768 - smoothing} * move, full);
}

}  // namespace

bool SkeletonJob::Validate() const {
  return settings && joints && modes.data && modes.size >= kJointCount && state && user && swapped;
}

bool SkeletonJob::Run() const {
  if (!Validate()) return false;
  SkeletonState& s = *state;
  JointMode m[kJointCount];
  for (uint32_t j = 0; j < kJointCount; ++j) m[j] = modes[j];
  *swapped = keep_sides(joints, s, settings->inferred_q15, m);
  *user = puppet_user_frame{};
  user->user_present = 1;
  Vec3Mm out[kJointCount];
  for (uint32_t j = 0; j < kJointCount; ++j) {
    const int32_t p = joints[j].parent;
    const uint16_t c = m[j].confidence_q15;
    if (c == 0 || c < settings->inferred_q15) {
      // Not placed this frame: its last place, or its parent's before it has one.
      out[j] = s.placed[j] ? s.position[j] : p >= 0 ? out[p] : m[j].position;
      user->tracking[j] = PUPPET_NOT_TRACKED;
      if (s.unseen[j] < kUnseenCap) ++s.unseen[j];
      continue;
    }
    Vec3Mm place = m[j].position;
    bool outlier = false;
    if (s.placed[j]) {
      const uint32_t allowed = uint32_t{joints[j].max_step_mm} * (s.unseen[j] + 1u);
      const Vec3Mm d = minus(place, s.position[j]);
      const uint32_t moved = length_mm(d);
      if (moved > allowed) {
        place = along(s.position[j], d, moved, allowed);
        outlier = true;
      }
    }
    if (p >= 0 && user->tracking[p] != PUPPET_NOT_TRACKED) {
      const Vec3Mm& parent = out[p];
      const Bounds b = bone_bounds(*this, j);
      Vec3Mm bone = minus(place, parent);
      uint32_t length = length_mm(bone);
      if (length == 0) bone = {0, -1, 0}, length = 1;  // no direction: hang it down
      if (length < b.lo || length > b.hi) {
        place = along(parent, bone, length, length < b.lo ? b.lo : b.hi);
        outlier = true;
      }
    }
    if (s.placed[j]) {
      place = blend(s.position[j], place,
                    filter_weight(*this, j, length_mm(minus(place, s.position[j]))));
    }
    out[j] = place;
    user->tracking[j] = !outlier && c >= settings->tracked_q15 ? PUPPET_TRACKED : PUPPET_INFERRED;
    if (p >= 0 && user->tracking[j] == PUPPET_TRACKED && user->tracking[p] == PUPPET_TRACKED) {
      measure_bone(s, joints[j], j, m[j].position, m[p].position);
    }
    s.position[j] = place;
    s.placed[j] = 1;
    s.unseen[j] = 0;
  }
  for (uint32_t j = 0; j < kJointCount; ++j) {
    user->position_mm[j][0] = out[j].x;
    user->position_mm[j][1] = out[j].y;
    user->position_mm[j][2] = out[j].z;
  }
  return true;
}

void hold_skeleton(SkeletonState* state, puppet_user_frame* user) {
  *user = puppet_user_frame{};
  user->user_present = 1;
  for (uint32_t j = 0; j < kJointCount; ++j) {
    if (state->placed[j]) {
      user->position_mm[j][0] = state->position[j].x;
      user->position_mm[j][1] = state->position[j].y;
      user->position_mm[j][2] = state->position[j].z;
      user->tracking[j] = PUPPET_INFERRED;
    }
    if (state->unseen[j] < kUnseenCap) ++state->unseen[j];
  }
}

}  // namespace puppet::rt::tracker
