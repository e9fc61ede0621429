#include "tracker/synthetic/pose_set.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "model/joint_sets.h"
#include "sample/generator/performer.h"
#include "tracker/synthetic/body_shape.h"
#include "tracker/synthetic/posing.h"
#include "training/user_motion.h"

namespace puppet::trainer::tracker::synthetic {
namespace {

namespace kv1 = formats::kv1;

constexpr std::uint64_t kPerformerStream = 0x70657266;  // "perf"
constexpr std::uint64_t kSampleStream = 0x73616d70;     // "samp"

bool complete(const formats::UserFrame& f) {
  return std::none_of(f.state.begin(), f.state.end(), [](formats::TrackingState s) {
    return s == formats::TrackingState::NotTracked;
  });
}

void add_recording(const formats::Recording& recording, std::size_t step,
                   std::vector<Joints>& out) {
  const formats::Recording v1 = to_kinect_v1(recording);
  for (std::size_t f = 0; f < v1.frames.size(); f += std::max<std::size_t>(1, step)) {
    const formats::UserFrame& frame = v1.frames[f];
    if (!complete(frame)) continue;
    Joints j;
    std::copy(frame.position_mm.begin(), frame.position_mm.end(), j.begin());
    out.push_back(normalised_pose(j));
  }
}

// Performer `index`'s build and manner, from the seed; noise and tracking dropouts off, so
// the joints are the pose itself.
sample::Performer performer(std::uint64_t seed, int index) {
  RandomStream r = RandomStream::stream(seed, kPerformerStream, static_cast<std::uint64_t>(index));
  sample::Performer who;
  who.id = "synthetic-performer-" + std::to_string(index);
  who.height_mm = r.uniform(1450, 1950);
  who.walk_cycle_hz = r.uniform(0.7, 1.2);
  who.raise_deg = r.uniform(120, 175);
  who.lean_deg = r.uniform(8, 25);
  who.noise_mm = 0;
  who.dropouts_per_s = 0;
  return who;
}

// Thinning looks for near neighbours among the kept poses with the same left hand's cell:
// two poses within `min_mm` of each other have every joint, that hand too, within `min_mm`,
// so their cells are neighbours.
struct HandGrid {
  double cell;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> kept;

  static std::uint64_t key(long x, long y, long z) {
    const auto part = [](long v) { return static_cast<std::uint64_t>(v + (1L << 20)) & 0x1FFFFF; };
    return part(x) | part(y) << 21 | part(z) << 42;
  }
  long index(double v) const { return static_cast<long>(std::floor(v / cell)); }
};

}  // namespace

Joints normalised_pose(const Joints& joints) {
  return retarget(facing(joints), average_bones(1750));
}

double pose_distance(const Joints& a, const Joints& b) {
  double worst = 0;
  for (std::size_t j = 0; j < 20; ++j) worst = std::max(worst, formats::norm(a[j] - b[j]));
  return worst;
}

std::vector<std::size_t> thin_poses(const std::vector<Joints>& poses, double min_mm) {
  std::vector<std::size_t> kept;
  if (min_mm <= 0) {
    for (std::size_t i = 0; i < poses.size(); ++i) kept.push_back(i);
    return kept;
  }
  HandGrid grid{min_mm, {}};
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const formats::Vec3& hand = poses[i][kv1::HandLeft];
    const long x = grid.index(hand.x), y = grid.index(hand.y), z = grid.index(hand.z);
    bool near = false;
    for (long dx = -1; dx <= 1 && !near; ++dx) {
      for (long dy = -1; dy <= 1 && !near; ++dy) {
        for (long dz = -1; dz <= 1 && !near; ++dz) {
          const auto cell = grid.kept.find(HandGrid::key(x + dx, y + dy, z + dz));
          if (cell == grid.kept.end()) continue;
          for (std::uint32_t k : cell->second) {
            if (pose_distance(poses[i], poses[k]) < min_mm) {
              near = true;
              break;
            }
          }
        }
      }
    }
    if (near) continue;
    grid.kept[HandGrid::key(x, y, z)].push_back(static_cast<std::uint32_t>(i));
    kept.push_back(i);
  }
  return kept;
}

PoseSet collect_poses(const PoseSources& s, std::uint64_t seed) {
  std::vector<Joints> all;
  for (const formats::Recording& r : s.recordings) add_recording(r, s.recording_step, all);
  const std::size_t recorded = all.size();
  for (int p = 0; p < s.performers; ++p) {
    add_recording(sample::perform(performer(seed, p), sample::standard_script(), 30),
                  s.performer_step, all);
  }
  const std::size_t performed = all.size();
  for (std::size_t k = 0; k < s.sampled; ++k) {
    RandomStream r = RandomStream::stream(seed, kSampleStream, k);
    all.push_back(normalised_pose(sample_pose(s.styles, r)));
  }

  PoseSet set;
  set.candidates = all.size();
  for (std::size_t i : thin_poses(all, s.thinning_mm)) {
    set.poses.push_back(all[i]);
    if (i < recorded) {
      ++set.from_recordings;
    } else if (i < performed) {
      ++set.from_performers;
    } else {
      ++set.sampled;
    }
  }
  return set;
}

}  // namespace puppet::trainer::tracker::synthetic
