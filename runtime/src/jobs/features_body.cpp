#include "jobs/features_body.h"

#include "fixed/bits.h"
#include "fixed/isqrt.h"
#include "fixed/normalize.h"
#include "fixed/reciprocal.h"
#include "fixed/scale.h"

namespace puppet::rt {

namespace {

// Kinect v1 joints the body reads (NUI_SKELETON_POSITION_INDEX order).
enum : int {
  kHead = 3,
  kShoulderLeft = 4,
  kElbowLeft = 5,
  kWristLeft = 6,
  kShoulderRight = 8,
  kElbowRight = 9,
  kWristRight = 10,
  kHipLeft = 12,
  kKneeLeft = 13,
  kAnkleLeft = 14,
  kHipRight = 16,
  kKneeRight = 17,
  kAnkleRight = 18,
};
// The two midpoints the trunk needs.
constexpr int kMidHips = -1;
constexpr int kMidShoulders = -2;

struct Bone {
  int from, to;
  Vec3Q30 rest;  // direction before the bone is first seen: a person standing, arms down
};

constexpr Vec3Q30 kDown = {0, -kQ30One, 0};
constexpr Vec3Q30 kUp = {0, kQ30One, 0};
constexpr Vec3Q30 kRight = {kQ30One, 0, 0};

// The reference's bones, in its order (trainer::pose_bone_names()).
constexpr Bone kBones[kFeatureBones] = {
    {kShoulderLeft, kElbowLeft, kDown},
    {kElbowLeft, kWristLeft, kDown},
    {kShoulderRight, kElbowRight, kDown},
    {kElbowRight, kWristRight, kDown},
    {kHipLeft, kKneeLeft, kDown},
    {kKneeLeft, kAnkleLeft, kDown},
    {kHipRight, kKneeRight, kDown},
    {kKneeRight, kAnkleRight, kDown},
    {kMidHips, kMidShoulders, kUp},
    {kMidShoulders, kHead, kUp},
    {kShoulderLeft, kShoulderRight, kRight},
};

// The ten bones of the body size: these eight, the shoulder line and the trunk.
constexpr int kSizeBones[8][2] = {{kShoulderLeft, kElbowLeft},   {kElbowLeft, kWristLeft},
                                  {kShoulderRight, kElbowRight}, {kElbowRight, kWristRight},
                                  {kHipLeft, kKneeLeft},         {kKneeLeft, kAnkleLeft},
                                  {kHipRight, kKneeRight},       {kKneeRight, kAnkleRight}};

constexpr int64_t kQ14 = int64_t{1} << 14;  // the lateral vector's scale (mm * 2^14)

// Size updates are checked against the estimate once it has this many frames (reference).
constexpr uint16_t kSizeCheckedAfter = 8;

bool tracked(const BodyFrame& f, int joint) {
  if (joint == kMidHips) return f.tracked[kHipLeft] && f.tracked[kHipRight];
  if (joint == kMidShoulders) return f.tracked[kShoulderLeft] && f.tracked[kShoulderRight];
  return f.tracked[joint];
}

Vec3Mm sum(Vec3Mm a, Vec3Mm b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}

// The joint doubled, in half millimetres: a midpoint is the plain sum of its two joints.
Vec3Mm doubled(const BodyFrame& f, int joint) {
  if (joint == kMidHips) return sum(f.position[kHipLeft], f.position[kHipRight]);
  if (joint == kMidShoulders) return sum(f.position[kShoulderLeft], f.position[kShoulderRight]);
  return sum(f.position[joint], f.position[joint]);
}

// The vector between two joints in half millimetres; each component below 2^16.
Vec3Mm bone_vector(const BodyFrame& f, int from, int to) {
  const Vec3Mm a = doubled(f, from), b = doubled(f, to);
  return {b.x - a.x, b.y - a.y, b.z - a.z};
}

uint64_t squared_length(Vec3Mm v) {
  const int64_t x = v.x, y = v.y, z = v.z;
  return static_cast<uint64_t>(x * x + y * y + z * z);
}

// |v| for v in half millimetres, in mm * 2^12: sqrt(|v|^2 * 2^22), |v|^2 < 3 * 2^32.
uint32_t length_q12(Vec3Mm v) {
  return isqrt64_rounded(squared_length(v) << 22);
}

// A direction turned to the body and made unit: (hx x + hz z, y, -hz x + hx z) / |.|, the
// turned vector kept exact in 64 bits and rounded once to 31 bits before normalising.
void turned_unit(const FeatureState& state, Vec3Mm v, q30_t* out) {
  const int64_t hx = state.heading[0], hz = state.heading[1];
  const int64_t turned[3] = {hx * v.x + hz * v.z, int64_t{v.y} * kQ30One, hx * v.z - hz * v.x};
  uint64_t largest = 0;
  for (int64_t c : turned) {
    const uint64_t m = static_cast<uint64_t>(c < 0 ? -c : c);
    if (m > largest) largest = m;
  }
  int32_t scaled[3];
  scale_components(turned, 3, full_range_shift(largest), scaled);
  normalize_components(scaled, 3, out);
}

void update_size(const FeatureParams& params, const BodyFrame& frame, FeatureState& state) {
  const uint64_t m = frame_body_size_q16(frame);
  if (m == 0) return;
  const uint64_t s = state.size_q16;
  // A flying joint stretches one bone; the mean of ten moves far only when the tracker has
  // lost the body, and then the estimate should not follow.
  if (state.size_samples >= kSizeCheckedAfter && (m > 2 * s || 2 * m < s)) return;
  if (state.size_samples < params.size_frames) ++state.size_samples;
  const int64_t change =
      rounded_quotient(static_cast<int64_t>(m) - static_cast<int64_t>(s), state.size_samples);
  state.size_q16 = static_cast<uint32_t>(static_cast<int64_t>(s) + change);
}

void update_heading(const FeatureParams& params, const BodyFrame& frame, FeatureState& state) {
  // (ShoulderRight - ShoulderLeft) + (HipRight - HipLeft), below 2^16 mm: in mm * 2^14.
  const Vec3Mm* p = frame.position;
  const int64_t target[2] = {
      (int64_t{p[kShoulderRight].x} - p[kShoulderLeft].x + p[kHipRight].x - p[kHipLeft].x) * kQ14,
      (int64_t{p[kShoulderRight].z} - p[kShoulderLeft].z + p[kHipRight].z - p[kHipLeft].z) * kQ14};
  for (int a = 0; a < 2; ++a) {
    const int64_t l = state.lateral_q14[a];
    const int64_t next = state.has_body
                             ? l + shift_right_round((target[a] - l) * params.heading_rate_q16, 16)
                             : target[a];
    state.lateral_q14[a] = static_cast<int32_t>(next);
  }
  const int64_t lx = state.lateral_q14[0], lz = state.lateral_q14[1];
  // A body seen edge-on (|L| < 1 mm) has no usable lateral line: the last heading stays.
  if (lx * lx + lz * lz < kQ14 * kQ14) return;
  const int32_t lateral[3] = {state.lateral_q14[0], 0, state.lateral_q14[1]};
  q30_t unit[3];
  normalize_components(lateral, 3, unit);
  state.heading[0] = unit[0];
  state.heading[1] = unit[2];
}

void update_pose(const FeatureParams& params, const BodyFrame& frame, FeatureState& state) {
  const uint64_t min_length = params.min_bone_half_mm;  // half millimetres, as the bones
  for (size_t b = 0; b < kFeatureBones; ++b) {
    const Bone& bone = kBones[b];
    // A lost or collapsed bone keeps its last direction.
    if (!tracked(frame, bone.from) || !tracked(frame, bone.to)) continue;
    const Vec3Mm v = bone_vector(frame, bone.from, bone.to);
    if (squared_length(v) < min_length * min_length) continue;
    turned_unit(state, v, &state.pose[3 * b]);
  }
}

}  // namespace

int64_t rounded_quotient(int64_t num, uint32_t den) {
  const uint64_t u = static_cast<uint64_t>(num);
  const uint64_t magnitude = num < 0 ? 0u - u : u;
  const int64_t q = divide_rounded(magnitude, den);
  return num < 0 ? -q : q;
}

BodyFrame read_body_frame(const Vec3Mm* positions, const uint8_t* tracking) {
  BodyFrame f;
  const uint32_t limit = kFeatureMaxCoordinateMm;
  for (size_t j = 0; j < kFeatureJoints; ++j) {
    const Vec3Mm p = positions[j];
    const bool in_range =
        magnitude32(p.x) < limit && magnitude32(p.y) < limit && magnitude32(p.z) < limit;
    f.tracked[j] = in_range && (tracking[j] == 1 || tracking[j] == 2);
    // An untracked joint is never read; zero keeps every sum in range.
    f.position[j] = f.tracked[j] ? p : Vec3Mm{0, 0, 0};
  }
  return f;
}

Vec3Mm frame_root2(const BodyFrame& frame) {
  return doubled(frame, kMidHips);
}

uint32_t frame_body_size_q16(const BodyFrame& frame) {
  uint64_t total_q12 = 0;
  for (const auto& bone : kSizeBones) {
    if (!tracked(frame, bone[0]) || !tracked(frame, bone[1])) return 0;
    total_q12 += length_q12(bone_vector(frame, bone[0], bone[1]));
  }
  if (!tracked(frame, kMidHips) || !tracked(frame, kMidShoulders)) return 0;
  total_q12 += length_q12(bone_vector(frame, kShoulderLeft, kShoulderRight));
  total_q12 += length_q12(bone_vector(frame, kMidHips, kMidShoulders));
  // The mean of ten lengths below 2^15 * sqrt(3) mm: under 2^32 in Q16.
  return divide_rounded(total_q12 * 16, 10);
}

bool body_accepts(const FeatureParams& params, const FeatureState& state, const BodyFrame& frame) {
  // The torso (both hips, both shoulders) carries the root, the heading and the trunk.
  if (!tracked(frame, kMidHips) || !tracked(frame, kMidShoulders)) return false;
  if (state.has_body) {
    const Vec3Mm r = frame_root2(frame);
    const Vec3Mm step = {r.x - state.root2[0], r.y - state.root2[1], r.z - state.root2[2]};
    const uint64_t limit = params.root_jump_half_mm;
    return squared_length(step) <= limit * limit;
  }
  // A new body needs a first size estimate: every bone of it seen.
  return frame_body_size_q16(frame) > 0;
}

void update_body(const FeatureParams& params, const BodyFrame& frame, FeatureState& state) {
  if (!state.has_body) {
    // A new body starts from the reference's reset: standing, facing the sensor.
    for (size_t b = 0; b < kFeatureBones; ++b) {
      state.pose[3 * b] = kBones[b].rest.x;
      state.pose[3 * b + 1] = kBones[b].rest.y;
      state.pose[3 * b + 2] = kBones[b].rest.z;
    }
    state.heading[0] = kQ30One;
    state.heading[1] = 0;
    state.size_q16 = 0;
    state.size_samples = 0;
  }
  update_size(params, frame, state);
  update_heading(params, frame, state);
  const Vec3Mm r = frame_root2(frame);
  state.root2[0] = r.x;
  state.root2[1] = r.y;
  state.root2[2] = r.z;
  update_pose(params, frame, state);
}

void turn_to_body_q14(const FeatureState& state, int32_t x, int32_t z, int64_t* out_x,
                      int64_t* out_z) {
  const int64_t hx = state.heading[0], hz = state.heading[1];
  *out_x = shift_right_round(hx * x + hz * z, 16);
  *out_z = shift_right_round(hx * z - hz * x, 16);
}

}  // namespace puppet::rt
