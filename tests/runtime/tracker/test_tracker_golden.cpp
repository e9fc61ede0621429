// Golden output bits: the hand-built tracker (tracker_fixtures.h) over the drawn room as the
// Kinect v1's driver delivers it (640 x 480 raw 11-bit disparity, through the file's nominal
// table, with a little sensor noise and a few values past the table): the background learned,
// a person walking in and standing, a second, nearer one walking in beside them (who does not
// take the puppet), both leaving. Every output bit of every frame (fingerprint_step: the user
// frame's positions and tracking states, the trace's working image, mask, samples, parts,
// joints and confidences) is fingerprinted and held to the value recorded here, so a change of
// any step's arithmetic, however small, fails it; test_tracker_golden_realdata.cpp does the
// same on recorded depth.
#include <catch2/catch.hpp>

#include <cstdio>
#include <vector>

#include "tracker_fixtures.h"

using namespace puppet;
using namespace puppet::test::tracker;

namespace {

// Recorded with this test. A deliberate change of the tracker's results (any step of the
// runtime's, the hand-built tracker, the drawn frames) changes it: the test prints the new
// value to record here, and the commit says why the results changed. Recorded on x86-64;
// the runtime before the cost work of branch tracker-cost gave the same bits.
constexpr std::uint64_t kGolden = 0x403ffb54fe56dfe2ull;

constexpr int kLearning = 5;  // hand_tracker's background_frames
constexpr int kFrames = 80;

constexpr int kAway = -1000;  // a person's column when they are not in the room
constexpr int kEmpty = 64;    // from this frame on, nobody

// Where the people stand in frame f (their left column): the first walks in from the left at
// 2.5 m from frame kLearning and stops at column 150; the second walks in from the right at
// 2 m from frame 40, beside them.
int first_column(int f) {
  if (f < kLearning || f >= kEmpty) return kAway;
  const int walked = (f - kLearning) * 6 - 40;
  return walked < 150 ? walked : 150;
}
int second_column(int f) {
  return f < 40 || f >= kEmpty ? kAway : 320 - 4 * (f - 40);
}

// A fixed, target-independent hash of a frame and pixel: the noise and the stray values.
std::uint32_t mix(std::uint32_t f, std::uint32_t i) {
  std::uint32_t h = f * 0x9E3779B1u ^ i * 0x85EBCA77u;
  h ^= h >> 15;
  h *= 0x2C1B3C6Du;
  return h ^ (h >> 13);
}

RawScene frame(int f, const std::uint16_t* table) {
  Scene s = room();
  if (first_column(f) != kAway) stand(&s, first_column(f), first_column(f) + 39, 2500);
  if (second_column(f) != kAway) stand(&s, second_column(f), second_column(f) + 35, 2000);
  RawScene raw = raw11_doubled(s, table);
  for (std::size_t i = 0; i < raw.raw.size(); ++i) {
    const std::uint32_t h = mix(static_cast<std::uint32_t>(f), static_cast<std::uint32_t>(i));
    // One raw step either way on a reading now and then (about 40 mm at the wall, within the
    // background's margin); now and then a value past the table, which reads as nothing.
    if (raw.raw[i] != 2047 && (h & 7u) == 0)
      raw.raw[i] = static_cast<std::uint16_t>(raw.raw[i] + (h >> 8) % 3 - 1);
    if ((h & 0xFFFFu) == 0) raw.raw[i] = static_cast<std::uint16_t>(2048 + (h >> 16) % 2048);
  }
  return raw;
}

}  // namespace

TEST_CASE("golden: every output bit of the drawn room's raw frames, a person walking in") {
  const TrackerContents c = hand_tracker();
  REQUIRE(c.settings.background_frames == kLearning);
  TrackerRun run(bytes_of(c));
  std::uint64_t hash = kFnvOffset;
  int present = 0;
  for (int f = 0; f < kFrames; ++f) {
    const RawScene raw = frame(f, c.depth_table.data());
    const puppet_user_frame user = run.step(raw.image());
    const puppet_tracker_trace trace = run.trace();
    hash = fingerprint_step(user, trace, hash);
    present += user.user_present;
    INFO("frame " << f);
    // What the frames mean, so that the hash is not recorded on nonsense: nobody while the
    // room is learned or before the first person is in view, the first person followed (at
    // 2.5 m, not the nearer one) while they are there, let go lost_frames after they leave.
    if (f <= kLearning) CHECK(user.user_present == 0);
    if (f >= 20 && f < kEmpty) {
      REQUIRE(trace.person_found == 1);
      CHECK(user.position_mm[rtk::kHipCenter][2] > 2400);
    }
    if (f > kEmpty + c.settings.lost_frames) CHECK(user.user_present == 0);
  }
  std::printf(
      "[measured] golden fingerprint of the hand-built tracker over %d raw frames: "
      "0x%016llx (%d with the user)\n",
      kFrames, static_cast<unsigned long long>(hash), present);
  INFO(
      "the tracker's output bits changed: if the change of results is meant, record the "
      "value printed above as kGolden in tests/runtime/tracker/test_tracker_golden.cpp and "
      "say why in the commit");
  CHECK(hash == kGolden);
}

TEST_CASE("the fingerprint sees one flipped bit of each output it holds") {
  // The golden frames up to one with the person (so that every part of the trace has something
  // in it), its outputs copied, and each copy's one bit flipped: the fingerprint differs
  // every time.
  const TrackerContents c = hand_tracker();
  TrackerRun run(bytes_of(c));
  puppet_user_frame user{};
  for (int f = 0; f <= 30; ++f) user = run.step(frame(f, c.depth_table.data()).image());
  const puppet_tracker_trace trace = run.trace();
  REQUIRE(trace.sampled_pixels > 0);
  const std::uint64_t base = fingerprint_step(user, trace);
  std::vector<std::uint8_t> mask(trace.mask, trace.mask + kWidth * kHeight);
  std::vector<std::uint16_t> depth(trace.depth_mm, trace.depth_mm + kWidth * kHeight);
  std::vector<std::uint32_t> pixels(trace.sample_pixel, trace.sample_pixel + trace.sampled_pixels);
  std::vector<std::uint8_t> parts(trace.sample_part, trace.sample_part + trace.sampled_pixels);
  const auto differs = [&](puppet_user_frame u, puppet_tracker_trace t) {
    t.mask = mask.data();
    t.depth_mm = depth.data();
    t.sample_pixel = pixels.data();
    t.sample_part = parts.data();
    const bool changed = fingerprint_step(u, t) != base;
    mask.assign(trace.mask, trace.mask + kWidth * kHeight);
    depth.assign(trace.depth_mm, trace.depth_mm + kWidth * kHeight);
    pixels.assign(trace.sample_pixel, trace.sample_pixel + trace.sampled_pixels);
    parts.assign(trace.sample_part, trace.sample_part + trace.sampled_pixels);
    return changed;
  };
  puppet_user_frame u = user;
  u.position_mm[19][2] ^= 1 << 30;
  CHECK(differs(u, trace));
  u = user;
  u.tracking[7] ^= 1;
  CHECK(differs(u, trace));
  puppet_tracker_trace t = trace;
  t.vote_confidence_q15[3] ^= 1;
  CHECK(differs(user, t));
  t = trace;
  t.vote_joint_mm[0][1] ^= 1;
  CHECK(differs(user, t));
  mask[kWidth * kHeight - 1] ^= 1;
  CHECK(differs(user, trace));
  depth[12345] ^= 0x8000;
  CHECK(differs(user, trace));
  parts.back() ^= 1;
  CHECK(differs(user, trace));
  pixels.front() ^= 1;
  CHECK(differs(user, trace));
}
