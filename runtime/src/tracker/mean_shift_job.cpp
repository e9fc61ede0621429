#include "tracker/mean_shift_job.h"

#include "fixed/bits.h"
#include "fixed/reciprocal.h"
#include "tracker/tracker_math.h"

namespace puppet::rt::tracker {
namespace {

// The weighted sums of the votes inside the ball around a point.
struct Ball {
  uint64_t weight = 0;
  int64_t x = 0, y = 0, z = 0;
};

struct Joint {
  const Vote* votes;
  uint32_t count;
  int32_t radius;
};

Ball gather(const Joint& j, const Vec3Mm& at) {
  Ball b;
  const int32_t r = j.radius, r2 = j.radius * j.radius;
  for (uint32_t i = 0; i < j.count; ++i) {
    const Vote& v = j.votes[i];
    const int32_t dx = v.x - at.x, dy = v.y - at.y, dz = v.z - at.z;
    // Each |d| <= 1000 once inside the cube, so the squares fit int32.
    if (dx > r || dx < -r || dy > r || dy < -r || dz > r || dz < -r) continue;
    if (dx * dx + dy * dy + dz * dz > r2) continue;
    b.weight += v.weight;
    b.x += int64_t{v.weight} * v.x;
    b.y += int64_t{v.weight} * v.y;
    b.z += int64_t{v.weight} * v.z;
  }
  return b;
}

// The weighted mean of a ball's votes (weight > 0); the weight of at most 4096 votes of
// at most 255 * 3906 each stays below 2^32.
Vec3Mm mean_of(const Ball& b) {
  const uint32_t w = static_cast<uint32_t>(b.weight);
  return {divide_signed_rounded(b.x, w), divide_signed_rounded(b.y, w),
          divide_signed_rounded(b.z, w)};
}

bool same(const Vec3Mm& a, const Vec3Mm& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}

bool near_any(const Vec3Mm* points, uint32_t n, const Vec3Mm& p, int32_t distance) {
  for (uint32_t i = 0; i < n; ++i) {
    const int32_t dx = points[i].x - p.x, dy = points[i].y - p.y, dz = points[i].z - p.z;
    if (dx <= distance && dx >= -distance && dy <= distance && dy >= -distance && dz <= distance &&
        dz >= -distance) {
      return true;
    }
  }
  return false;
}

struct Mode {
  Vec3Mm at;
  uint64_t weight;  // inside its ball
};

Mode climb(const Joint& j, Vec3Mm at, uint32_t iterations) {
  Ball b = gather(j, at);
  for (uint32_t step = 0; step < iterations && b.weight > 0; ++step) {
    const Vec3Mm next = mean_of(b);
    if (same(next, at)) break;
    at = next;
    b = gather(j, at);
  }
  return {at, b.weight};
}

JointMode find_mode(const Joint& j, uint32_t iterations, const Vec3Mm* hint) {
  JointMode out;
  if (j.count == 0) return out;
  Ball all;
  const Vote* heaviest = &j.votes[0];
  for (uint32_t i = 0; i < j.count; ++i) {
    const Vote& v = j.votes[i];
    all.weight += v.weight;
    all.x += int64_t{v.weight} * v.x;
    all.y += int64_t{v.weight} * v.y;
    all.z += int64_t{v.weight} * v.z;
    if (v.weight > heaviest->weight) heaviest = &v;
  }
  const Vec3Mm seeds[3] = {
      mean_of(all), {heaviest->x, heaviest->y, heaviest->z}, hint ? *hint : Vec3Mm{0, 0, 0}};
  Mode best = {seeds[0], 0};
  Vec3Mm found[3];
  uint32_t climbed = 0;
  for (uint32_t s = 0; s < (hint ? 3u : 2u); ++s) {
    // A seed within an eighth of the bandwidth of a mode already found would climb to it.
    if (near_any(found, climbed, seeds[s], j.radius >> 3)) continue;
    const Mode m = climb(j, seeds[s], iterations);
    found[climbed++] = m.at;
    if (s == 0 || m.weight > best.weight) best = m;
  }
  out.position = best.at;
  out.confidence_q15 =
      static_cast<uint16_t>(divide_rounded(best.weight << 15, static_cast<uint32_t>(all.weight)));
  return out;
}

}  // namespace

bool MeanShiftJob::Validate() const {
  // Hints within 2^20 mm keep every difference to a vote inside int32.
  for (size_t j = 0; j < hints.size; ++j) {
    const Vec3Mm& h = hints[j];
    if (magnitude32(h.x) > (1u << 20) || magnitude32(h.y) > (1u << 20) ||
        magnitude32(h.z) > (1u << 20)) {
      return false;
    }
  }
  return votes.data && capacity >= 1 && capacity <= 4096 &&
         votes.size >= uint64_t{kJointCount} * capacity && lists.data &&
         lists.size >= kJointCount && joints && iterations >= 1 &&
         (hints.size == 0 || (hints.data && hints.size >= kJointCount)) &&
         (hints.size != 0 || hinted == 0) && modes.data && modes.size >= kJointCount;
}

bool MeanShiftJob::Run() const {
  if (!Validate()) return false;
  for (uint32_t j = 0; j < kJointCount; ++j) {
    const uint32_t count = lists[j].count < capacity ? lists[j].count : capacity;
    const Joint joint = {votes.data + j * capacity, count, joints[j].bandwidth_mm};
    const Vec3Mm* hint = (hinted >> j) & 1u ? &hints[j] : nullptr;
    modes[j] = find_mode(joint, iterations, hint);
  }
  return true;
}

}  // namespace puppet::rt::tracker
