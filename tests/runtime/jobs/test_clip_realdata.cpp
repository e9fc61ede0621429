// ClipSampleJob on a real clip: the Husky's walk (../shared/data/characters/glb/Husky.glb,
// resampled at 30 fps by formats::load_character), quantised by the writer's rule and
// sampled ten times per frame, against double slerp of the unquantised keys. Also measured:
// what the stored q15 keys lose alone, and what a 6-byte smallest-three encoding would lose
// (the alternative the 8-byte key was chosen over).
#include <catch2/catch.hpp>

#include <algorithm>

#include "clip_reference.h"
#include "error_stats.h"
#include "inputs/inputs.h"
#include "test_paths.h"

using namespace puppet;
using namespace puppet::rt;
using namespace puppet::test;

namespace {

DQuat to_dquat(const formats::Quat& q) {
  return {q.w, q.x, q.y, q.z};
}

// Smallest three in 48 bits: the largest component's index (2 bits, made positive) and the
// other three in 15 bits each over [-1/sqrt 2, 1/sqrt 2]; the largest rebuilt from the norm.
DQuat smallest_three_round_trip(DQuat q) {
  double c[4] = {q.w, q.x, q.y, q.z};
  int largest = 0;
  for (int i = 1; i < 4; ++i) largest = std::fabs(c[i]) > std::fabs(c[largest]) ? i : largest;
  const double sign = c[largest] < 0 ? -1 : 1;
  const double scale = 16383 * std::sqrt(2.0);
  double sum = 0;
  for (int i = 0; i < 4; ++i) {
    if (i == largest) continue;
    c[i] = std::round(c[i] * sign * scale) / scale;
    sum += c[i] * c[i];
  }
  c[largest] = std::sqrt(std::max(0.0, 1 - sum));
  return {c[0], c[1], c[2], c[3]};
}

}  // namespace

TEST_CASE("sampling the Husky's walk matches slerp of its keys") {
  const formats::Character husky = formats::load_character(shared_data("characters/glb/Husky.glb"));
  const formats::Motion* walk = nullptr;
  std::string names;
  for (const formats::Motion& clip : husky.clips) {
    names += clip.name + " ";
    if (clip.name == "Walk" || (walk == nullptr && clip.name.find("Walk") != std::string::npos))
      walk = &clip;
  }
  INFO("clips: " << names);
  REQUIRE(walk != nullptr);
  const size_t frames = walk->frame_count(), joints = walk->joint_count;
  REQUIRE(frames >= 2);

  StoredClip clip;
  clip.header.frame_count = static_cast<uint16_t>(frames);
  clip.header.joint_count = static_cast<uint16_t>(joints);
  clip.header.fps = static_cast<int32_t>(std::lround(walk->fps * 65536));
  clip.header.flags = kClipLoop;
  // The walk is in place (joint 0 never moves), so the translation track stored is the first
  // joint whose translation does move: the lerp is then tried on a real path.
  size_t moving = 0;
  for (size_t j = 0; j < joints && moving == 0; ++j) {
    for (size_t f = 1; f < frames; ++f) {
      const formats::Vec3 a = walk->translation(0, j), b = walk->translation(f, j);
      if (a.x != b.x || a.y != b.y || a.z != b.z) moving = j;
    }
  }
  std::vector<ClipKeyRecord>& keys = clip.keys;
  WorstError stored{"q15 keys (8 bytes) against the unquantised keys (degrees)"};
  WorstError three{"smallest-three keys (6 bytes) against the unquantised keys (degrees)"};
  for (size_t f = 0; f < frames; ++f) {
    for (size_t j = 0; j < joints; ++j) {
      const DQuat q = normalized(to_dquat(walk->rotation(f, j)));
      keys.push_back(quantise_key(q));
      stored.add(angle_between(dequantise_key(keys.back()), q) * kRadToDeg,
                 {(long long)f, (long long)j});
      three.add(angle_between(smallest_three_round_trip(q), q) * kRadToDeg,
                {(long long)f, (long long)j});
    }
    const formats::Vec3 t = walk->translation(f, moving);
    clip.translations.push_back({static_cast<int32_t>(std::lround(t.x)),
                                 static_cast<int32_t>(std::lround(t.y)),
                                 static_cast<int32_t>(std::lround(t.z))});
  }

  WorstError own{"ClipSampleJob against double nlerp of the stored keys (micro-degrees)"};
  WorstError total{"ClipSampleJob against double slerp of the unquantised keys (degrees)"};
  WorstError root{"translation against double lerp of the unrounded path (mm)"};
  std::vector<QuatQ30> out;
  Vec3Mm translation{};
  for (size_t f = 0; f + 1 < frames; ++f) {
    for (int k = 0; k < 10; ++k) {
      const int32_t time = static_cast<int32_t>(std::lround((f + k / 10.0) / walk->fps * 65536));
      REQUIRE(clip.sample(time, out, &translation));
      const auto [g, t] = key_pair(clip.header, clip_frame_position(clip.header, time));
      for (size_t j = 0; j < joints; ++j) {
        const DQuat got = from_q30(out[j]);
        own.add(angle_between(got, nlerp(widened_key(keys[g * joints + j]),
                                         widened_key(keys[(g + 1) * joints + j]), t)) *
                    kRadToDeg * 1e6,
                {time, (long long)j});
        const DQuat reference =
            slerp(to_dquat(walk->rotation(g, j)), to_dquat(walk->rotation(g + 1, j)), t);
        total.add(angle_between(got, reference) * kRadToDeg, {time, (long long)j});
      }
      const formats::Vec3 a = walk->translation(g, moving), b = walk->translation(g + 1, moving);
      root.add(translation.x - (a.x + (b.x - a.x) * t), {time, 0});
      root.add(translation.y - (a.y + (b.y - a.y) * t), {time, 1});
      root.add(translation.z - (a.z + (b.z - a.z) * t), {time, 2});
    }
  }
  std::printf(
      "[measured] Husky %s: %zu frames at %.1f fps, %zu joints; translation of joint %zu (%s)\n",
      walk->name.c_str(), frames, walk->fps, joints, moving,
      husky.skeleton.joints[moving].name.c_str());
  stored.print();
  three.print();
  own.print();
  total.print();
  root.print();
  CHECK(own.worst() <= 2.0);
  CHECK(total.worst() <= 0.01);
  CHECK(root.worst() <= 1.0);
}
