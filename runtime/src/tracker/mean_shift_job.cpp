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

// The votes one search reads: a joint's list, or a pair's two lists read one after the other
// (no copy); for a pair's second mode only the votes farther than `apart` from `away`; for a
// joint within its parent's reach only those at most `tether` from the parent.
struct Pool {
  const Vote* list[2];
  uint32_t count[2];
  int32_t radius;
  bool excluding;
  Vec3Mm away;
  int32_t apart;  // 2 * radius
  bool tethered = false;
  Vec3Mm parent = {0, 0, 0};
  int32_t tether = 0;  // bone_max_mm + bandwidth_mm <= 3000
};

// The cube of half-side `half` around a point, as its lowest corner: -half <= v - c <= half
// on an axis is one unsigned compare, 0 <= v - corner <= 2 half (corners lie within 2^21 of
// the origin and votes within int16, so no difference leaves int32).
struct Cube {
  int32_t x, y, z;  // the corner
  uint32_t side;    // 2 half
  Cube(const Vec3Mm& c, int32_t half)
      : x(c.x - half), y(c.y - half), z(c.z - half), side(2 * static_cast<uint32_t>(half)) {}
  bool holds(const Vote& v) const {
    return static_cast<uint32_t>(v.x - x) <= side && static_cast<uint32_t>(v.y - y) <= side &&
           static_cast<uint32_t>(v.z - z) <= side;
  }
};

// Farther than `apart` from `away` (a vote a pair's second search may read). Outside the
// cube surely; inside it every |d| <= 2000, so the squares fit int32.
bool outside(const Pool& p, const Cube& near, const Vote& v) {
  if (!near.holds(v)) return true;
  const int32_t dx = v.x - p.away.x, dy = v.y - p.away.y, dz = v.z - p.away.z, a = p.apart;
  return dx * dx + dy * dy + dz * dz > a * a;
}

// The pool's filters as cubes made once a search.
struct Filters {
  Cube near;   // around `away`, half-side `apart`
  Cube leash;  // around `parent`, half-side `tether`
  explicit Filters(const Pool& p) : near(p.away, p.apart), leash(p.parent, p.tether) {}
};

// A vote the search may read. Within the leash's cube every |d| <= 3000, so the squares fit
// int32.
bool admitted(const Pool& p, const Filters& f, const Vote& v) {
  if (p.excluding && !outside(p, f.near, v)) return false;
  if (!p.tethered) return true;
  if (!f.leash.holds(v)) return false;
  const int32_t dx = v.x - p.parent.x, dy = v.y - p.parent.y, dz = v.z - p.parent.z;
  return dx * dx + dy * dy + dz * dz <= p.tether * p.tether;
}

void add(Ball& b, const Vote& v) {
  b.weight += v.weight;
  b.x += int64_t{v.weight} * v.x;
  b.y += int64_t{v.weight} * v.y;
  b.z += int64_t{v.weight} * v.z;
}

// The votes near a point, copied out of the pool so that the next gathers read them alone:
// every vote of the pool the search may read within the reach (1.5 radii) of `centre` on
// every axis. A ball around a point within the slack (half a radius) of the centre on every
// axis holds no vote beyond the reach, so a gather there finds in the copy exactly what it
// would in the pool. Mean shift's later moves are short, so most of a climb's gathers read
// the copy, a few of the pool (a wider reach holds more votes than it saves gathers of the
// pool, a narrower one the reverse; 1.5 radii took the fewest instructions). The copy keeps
// the last ball gathered from it, each vote marked (Vote::reserved) when inside it, and the
// next gather only adds the votes that came in and takes away those that left: the sums are
// of integers, exact whatever their order.
struct Nearby {
  Vote* votes;  // room for the pool's votes
  uint32_t count;
  bool valid;
  Vec3Mm centre;
  Ball ball;  // of the votes marked
};

int32_t slack(const Pool& p) {
  return p.radius / 2;
}

void take(Ball& b, const Vote& v) {
  b.weight -= v.weight;
  b.x -= int64_t{v.weight} * v.x;
  b.y -= int64_t{v.weight} * v.y;
  b.z -= int64_t{v.weight} * v.z;
}

// Within the ball of radius^2 r2 around `at`, for a vote within 2000 mm of it on every axis
// (the squares fit int32).
inline bool within(int32_t r2, const Vec3Mm& at, const Vote& v) {
  const int32_t dx = v.x - at.x, dy = v.y - at.y, dz = v.z - at.z;
  return dx * dx + dy * dy + dz * dz <= r2;
}

// The ball at `at` from the pool, copying the votes within the reach of it into `nearby`,
// marked. Every copied vote lies within the reach (at most 1500 mm on every axis).
template <bool kFiltered>
Ball gather_pool(const Pool& p, const Vec3Mm& at, Nearby& nearby) {
  const int32_t r2 = p.radius * p.radius;
  const Cube reach(at, p.radius + slack(p));
  const Filters filters(p);
  Ball b;
  uint32_t n = 0;
  for (uint32_t l = 0; l < 2; ++l) {
    for (uint32_t i = 0; i < p.count[l]; ++i) {
      const Vote& v = p.list[l][i];
      if (!reach.holds(v) || (kFiltered && !admitted(p, filters, v))) continue;
      Vote& copy = nearby.votes[n++];
      copy = v;
      copy.reserved = within(r2, at, v) ? 1 : 0;
      if (copy.reserved) add(b, v);
    }
  }
  nearby = {nearby.votes, n, true, at, b};
  return b;
}

bool same(const Vec3Mm& a, const Vec3Mm& b) {
  return a.x == b.x && a.y == b.y && a.z == b.z;
}

Ball gather(const Pool& p, const Vec3Mm& at, Nearby& nearby) {
  const Vec3Mm& c = nearby.centre;
  const uint32_t r = static_cast<uint32_t>(slack(p));
  if (!nearby.valid || magnitude32(at.x - c.x) > r || magnitude32(at.y - c.y) > r ||
      magnitude32(at.z - c.z) > r) {
    return p.excluding || p.tethered ? gather_pool<true>(p, at, nearby)
                                     : gather_pool<false>(p, at, nearby);
  }
  // `at` within the slack of the centre, the copy's votes within the reach of it: each
  // within 2 radii (2000 mm) of `at`.
  const int32_t r2 = p.radius * p.radius;
  Ball& b = nearby.ball;
  for (uint32_t i = 0; i < nearby.count; ++i) {
    Vote& v = nearby.votes[i];
    const uint16_t inside = within(r2, at, v) ? 1 : 0;
    if (inside == v.reserved) continue;
    v.reserved = inside;
    if (inside) {
      add(b, v);
    } else {
      take(b, v);
    }
  }
  return b;
}

// num / den for a den that may reach 2^33 (a pair's two full lists): both halved until den
// fits the runtime's 32-bit divisor. A single list's weight stays below 2^32 (4096 votes of
// at most 255 * 3906), so it divides unchanged.
uint32_t narrowed(uint64_t den, int* shift) {
  *shift = 0;
  while (den >> 32) den >>= 1, ++*shift;
  return static_cast<uint32_t>(den);
}

// The weighted mean of a ball's votes (weight > 0).
Vec3Mm mean_of(const Ball& b) {
  int k = 0;
  const uint32_t w = narrowed(b.weight, &k);
  return {divide_signed_rounded(shift_right_floor(b.x, k), w),
          divide_signed_rounded(shift_right_floor(b.y, k), w),
          divide_signed_rounded(shift_right_floor(b.z, k), w)};
}

// part / whole in q15, times `scale` (1, or 2 for a pair's mode: its share of one of the two
// joints' weight), at most 1.
uint16_t share_q15(uint64_t part, uint64_t whole, uint32_t scale) {
  int k = 0;
  const uint32_t w = narrowed(whole, &k);
  const uint32_t q = divide_rounded((part >> k) * (uint64_t{scale} << 15), w);
  return static_cast<uint16_t>(q > 32768 ? 32768 : q);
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
  Vec3Mm at = {0, 0, 0};
  uint64_t weight = 0;  // inside its ball; 0: no votes
  uint64_t total = 0;   // of the votes searched
};

Mode climb(const Pool& p, Vec3Mm at, uint32_t iterations, Nearby& nearby) {
  Ball b = gather(p, at, nearby);
  for (uint32_t step = 0; step < iterations && b.weight > 0; ++step) {
    const Vec3Mm next = mean_of(b);
    if (same(next, at)) break;
    at = next;
    b = gather(p, at, nearby);
  }
  return {at, b.weight, 0};
}

constexpr uint32_t kMaxHints = 2;

// The densest mode of the pool: seeds the votes' weighted mean, the heaviest vote (the first
// on a tie) and the hints; the most weight in its ball wins, the earlier seed on a tie.
// `scratch` has room for the pool's votes.
Mode find_mode(const Pool& p, uint32_t iterations, const Vec3Mm* const* hints, uint32_t hinted,
               Vote* scratch) {
  Ball all;
  const Vote* heaviest = nullptr;
  const Filters filters(p);
  for (uint32_t l = 0; l < 2; ++l) {
    for (uint32_t i = 0; i < p.count[l]; ++i) {
      const Vote& v = p.list[l][i];
      if (!admitted(p, filters, v)) continue;
      add(all, v);
      if (!heaviest || v.weight > heaviest->weight) heaviest = &v;
    }
  }
  if (!heaviest) return Mode{};
  Vec3Mm seeds[2 + kMaxHints] = {mean_of(all), {heaviest->x, heaviest->y, heaviest->z}};
  uint32_t n = 2;
  for (uint32_t h = 0; h < hinted; ++h) seeds[n++] = *hints[h];
  Mode best;
  Vec3Mm found[2 + kMaxHints];
  uint32_t climbed = 0;
  Nearby nearby = {scratch, 0, false, {0, 0, 0}, Ball{}};
  for (uint32_t s = 0; s < n; ++s) {
    // A seed within an eighth of the bandwidth of a mode already found would climb to it.
    if (near_any(found, climbed, seeds[s], p.radius >> 3)) continue;
    const Mode m = climb(p, seeds[s], iterations, nearby);
    found[climbed++] = m.at;
    if (s == 0 || m.weight > best.weight) best = m;
  }
  best.total = all.weight;
  return best;
}

JointMode single(const MeanShiftJob& j, uint32_t joint) {
  const uint32_t count = j.lists[joint].count < j.capacity ? j.lists[joint].count : j.capacity;
  const TrackerJoint& r = j.joints[joint];
  Pool p = {{j.votes.data + joint * j.capacity, nullptr},
            {count, 0},
            r.bandwidth_mm,
            false,
            {0, 0, 0},
            0};
  // Within the parent's reach: only the votes a bone's length (and a kernel) from the parent
  // as placed this frame (parents precede children); a parent without votes bounds nothing.
  if (r.flags & kJointWithinReach) {
    const JointMode& parent = j.modes[static_cast<size_t>(r.parent)];
    if (parent.confidence_q15 > 0) {
      p.tethered = true;
      p.parent = parent.position;
      p.tether = int32_t{r.bone_max_mm} + r.bandwidth_mm;
    }
  }
  const uint32_t hinted = (j.hinted >> joint) & 1u;
  const Vec3Mm* hint = hinted ? &j.hints[joint] : nullptr;
  const Mode m = find_mode(p, j.iterations, &hint, hinted, j.nearby.data);
  JointMode out;
  if (m.total == 0) return out;
  out.position = m.at;
  out.confidence_q15 = share_q15(m.weight, m.total, 1);
  return out;
}

int64_t distance_squared(const Vec3Mm& a, const Vec3Mm& b) {
  const int64_t dx = int64_t{a.x} - b.x, dy = int64_t{a.y} - b.y, dz = int64_t{a.z} - b.z;
  return dx * dx + dy * dy + dz * dz;
}

// Joint `a` (flagged kJointSidesByChain) and its mirror `b` from both lists, after their
// parents are placed: the densest mode, the densest of the votes farther than twice the
// bandwidth from it, and the two given to the sides by the parents.
void paired(const MeanShiftJob& j, uint32_t a, uint32_t b) {
  const uint32_t ca = j.lists[a].count < j.capacity ? j.lists[a].count : j.capacity;
  const uint32_t cb = j.lists[b].count < j.capacity ? j.lists[b].count : j.capacity;
  const int32_t radius = j.joints[a].bandwidth_mm;
  Pool p = {{j.votes.data + a * j.capacity, j.votes.data + b * j.capacity},
            {ca, cb},
            radius,
            false,
            {0, 0, 0},
            2 * radius};
  const Vec3Mm* hints[kMaxHints];
  uint32_t hinted = 0;
  if ((j.hinted >> a) & 1u) hints[hinted++] = &j.hints[a];
  if ((j.hinted >> b) & 1u) hints[hinted++] = &j.hints[b];
  const Mode first = find_mode(p, j.iterations, hints, hinted, j.nearby.data);
  JointMode m[2];
  if (first.total == 0) {
    j.modes[a] = j.modes[b] = JointMode{};
    return;
  }
  m[0] = {first.at, share_q15(first.weight, first.total, 2)};
  p.excluding = true;
  p.away = first.at;
  const Mode second = find_mode(p, j.iterations, hints, hinted, j.nearby.data);
  if (second.total > 0) m[1] = {second.at, share_q15(second.weight, first.total, 2)};
  // The chain: the assignment nearer the two parents as placed this frame. A parent without
  // votes decides nothing (the first mode is then a's, and the skeleton step's last-frame
  // test still puts the chains right).
  // Both parents exist: a flagged joint's parent is off the midline (the file's check).
  const int32_t parent_a = j.joints[a].parent, parent_b = j.joints[b].parent;
  const JointMode& pa = j.modes[static_cast<size_t>(parent_a)];
  const JointMode& pb = j.modes[static_cast<size_t>(parent_b)];
  if (pa.confidence_q15 > 0 && pb.confidence_q15 > 0) {
    int64_t keep = distance_squared(m[0].position, pa.position);
    int64_t swap = distance_squared(m[0].position, pb.position);
    if (m[1].confidence_q15 > 0) {
      keep += distance_squared(m[1].position, pb.position);
      swap += distance_squared(m[1].position, pa.position);
    }
    // Where both joints were last frame, too: feet together are a hand's width apart, less
    // than the knees' noise, while a frame moves them less.
    if (m[1].confidence_q15 > 0 && ((j.hinted >> a) & 1u) && ((j.hinted >> b) & 1u)) {
      keep +=
          distance_squared(m[0].position, j.hints[a]) + distance_squared(m[1].position, j.hints[b]);
      swap +=
          distance_squared(m[0].position, j.hints[b]) + distance_squared(m[1].position, j.hints[a]);
    }
    if (swap < keep) {
      const JointMode t = m[0];
      m[0] = m[1];
      m[1] = t;
    }
  }
  j.modes[a] = m[0];
  j.modes[b] = m[1];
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
         votes.size >= uint64_t{kJointCount} * capacity && nearby.data &&
         nearby.size >= 2 * capacity && lists.data && lists.size >= kJointCount && joints &&
         iterations >= 1 && (hints.size == 0 || (hints.data && hints.size >= kJointCount)) &&
         (hints.size != 0 || hinted == 0) && modes.data && modes.size >= kJointCount;
}

bool MeanShiftJob::Run() const {
  if (!Validate()) return false;
  // The joints on their own first (every parent a pair needs among them or in an earlier
  // pair: a paired joint's parent is placed before its pair, as parents precede children).
  for (uint32_t j = 0; j < kJointCount; ++j) {
    if (!(joints[j].flags & kJointSidesByChain)) modes[j] = single(*this, j);
  }
  for (uint32_t j = 0; j < kJointCount; ++j) {
    const uint32_t m = static_cast<uint32_t>(joints[j].mirror);
    if ((joints[j].flags & kJointSidesByChain) && j < m) paired(*this, j, m);
  }
  return true;
}

}  // namespace puppet::rt::tracker
