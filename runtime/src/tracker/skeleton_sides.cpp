// The skeleton step's part 1 (skeleton_job.h): each pair of mirrored chains kept on the
// side the last frame had it.
#include "tracker/skeleton_job.h"

namespace puppet::rt::tracker {
namespace {

int64_t distance_squared(const Vec3Mm& a, const Vec3Mm& b) {
  const int64_t dx = int64_t{a.x} - b.x, dy = int64_t{a.y} - b.y, dz = int64_t{a.z} - b.z;
  return dx * dx + dy * dy + dz * dz;
}

bool midline(const TrackerJoint* joints, int32_t j) {
  return joints[j].mirror == j;
}

// The first joint of the chain `j` belongs to (its highest ancestor below a midline joint),
// or -1 for a midline joint.
int32_t chain_of(const TrackerJoint* joints, int32_t j) {
  if (midline(joints, j)) return -1;
  while (joints[j].parent >= 0 && !midline(joints, joints[j].parent)) j = joints[j].parent;
  return j;
}

}  // namespace

bool keep_sides(const TrackerJoint* joints, const SkeletonState& state, uint16_t usable_q15,
                JointMode* modes) {
  int32_t chain[kJointCount];
  for (int32_t j = 0; j < kJointCount; ++j) chain[j] = chain_of(joints, j);
  bool swapped = false;
  for (int32_t a = 0; a < kJointCount; ++a) {
    // One pass per pair of chains, from the chain with the lower first joint.
    if (chain[a] != a || joints[a].mirror < a) continue;
    int64_t keep = 0, swap = 0;
    int32_t pairs = 0;
    for (int32_t k = 0; k < kJointCount; ++k) {
      if (chain[k] != a) continue;
      const int32_t m = joints[k].mirror;
      const bool usable = modes[k].confidence_q15 >= usable_q15 && modes[k].confidence_q15 > 0 &&
                          modes[m].confidence_q15 >= usable_q15 && modes[m].confidence_q15 > 0;
      if (!usable || !state.placed[k] || !state.placed[m]) continue;
      keep += distance_squared(modes[k].position, state.position[k]) +
              distance_squared(modes[m].position, state.position[m]);
      swap += distance_squared(modes[k].position, state.position[m]) +
              distance_squared(modes[m].position, state.position[k]);
      ++pairs;
    }
    const int64_t margin = int64_t{2} * kSwapMarginMm * kSwapMarginMm * pairs;
    if (pairs == 0 || 2 * swap >= keep || keep - swap <= margin) continue;
    for (int32_t k = 0; k < kJointCount; ++k) {
      if (chain[k] != a) continue;
      const JointMode t = modes[k];
      modes[k] = modes[joints[k].mirror];
      modes[joints[k].mirror] = t;
    }
    swapped = true;
  }
  return swapped;
}

}  // namespace puppet::rt::tracker
