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

namespace {

// Which joints of a chain a test reads or a swap moves.
enum class Joints { kAll, kRoot };

bool among(Joints which, int32_t k, int32_t root) {
  return which == Joints::kAll || k == root;
}

}  // namespace

bool keep_sides(const TrackerJoint* joints, const SkeletonState& state, uint16_t usable_q15,
                JointMode* modes) {
  int32_t chain[kJointCount];
  for (int32_t j = 0; j < kJointCount; ++j) chain[j] = chain_of(joints, j);
  const auto usable = [&](int32_t k) {
    const int32_t m = joints[k].mirror;
    return modes[k].confidence_q15 >= usable_q15 && modes[k].confidence_q15 > 0 &&
           modes[m].confidence_q15 >= usable_q15 && modes[m].confidence_q15 > 0 &&
           state.placed[k] && state.placed[m];
  };
  // The chain from `root` (its `which` joints, those both frames have) clearly nearer the
  // last frame swapped: less than half the cost, and by more than the margin per pair.
  const auto swap_is_better = [&](int32_t root, Joints which) {
    int64_t keep = 0, swap = 0;
    int32_t pairs = 0;
    for (int32_t k = 0; k < kJointCount; ++k) {
      if (chain[k] != root || !among(which, k, root) || !usable(k)) continue;
      const int32_t m = joints[k].mirror;
      keep += distance_squared(modes[k].position, state.position[k]) +
              distance_squared(modes[m].position, state.position[m]);
      swap += distance_squared(modes[k].position, state.position[m]) +
              distance_squared(modes[m].position, state.position[k]);
      ++pairs;
    }
    const int64_t margin = int64_t{2} * kSwapMarginMm * kSwapMarginMm * pairs;
    return pairs > 0 && 2 * swap < keep && keep - swap > margin;
  };
  const auto swap_chain = [&](int32_t root, Joints which) {
    for (int32_t k = 0; k < kJointCount; ++k) {
      if (chain[k] != root || !among(which, k, root)) continue;
      const JointMode t = modes[k];
      modes[k] = modes[joints[k].mirror];
      modes[joints[k].mirror] = t;
    }
  };
  bool swapped = false;
  for (int32_t a = 0; a < kJointCount; ++a) {
    // One pass per pair of chains, from the chain with the lower first joint.
    if (chain[a] != a || joints[a].mirror < a) continue;
    // A chain whose joints are sought within their parents' reach (the arms) hangs from its
    // first pair (the shoulders), which then decides for the whole chain on its own: hands
    // that meet would otherwise carry the arms across, shoulders and all, and keep them there
    // frame after frame. Other chains (the legs, placed by the chain) as a whole.
    bool reaching = false;
    for (int32_t k = 0; k < kJointCount; ++k) {
      if (chain[k] == a && k != a && (joints[k].flags & kJointWithinReach)) reaching = true;
    }
    const Joints tested = reaching && usable(a) ? Joints::kRoot : Joints::kAll;
    if (swap_is_better(a, tested)) swap_chain(a, Joints::kAll), swapped = true;
  }
  return swapped;
}

}  // namespace puppet::rt::tracker
