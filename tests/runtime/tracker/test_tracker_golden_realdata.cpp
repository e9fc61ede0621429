// Golden output bits on recorded depth: the hand-built tracker (tracker_fixtures.h) over a
// whole MSR Action3D depth sequence (../shared/data, read by formats' depth map reader, with
// the dataset's own cut of the background: PUPPET_DEPTH_BACKGROUND_REMOVED), every output bit
// of every frame fingerprinted (fingerprint_step) and held to the value recorded here. The
// drawn room's raw frames are test_tracker_golden.cpp's; this one holds the runtime to real
// depth, with its holes, ragged edges and a person who moves as people do.
#include <catch2/catch.hpp>

#include <cstdio>

#include "test_paths.h"
#include "tracker_fixtures.h"

using namespace puppet;
using namespace puppet::test::tracker;

namespace {

// Recorded with this test. A deliberate change of the tracker's results (any step of the
// runtime's, the hand-built tracker) changes it: the test prints the new value to record
// here, and the commit says why the results changed. Recorded on x86-64; the runtime before
// the cost work of branch tracker-cost gave the same bits.
constexpr std::uint64_t kGolden = 0xafa447d82ac22d49ull;

constexpr const char* kSequence = "depth/msr-action3d-full/a01_s09_e01_sdepth.mat";

}  // namespace

TEST_CASE("golden: every output bit of an MSR Action3D depth sequence") {
  const std::vector<Scene> frames = msr_scenes(test::shared_data(kSequence), 0, 100000);
  REQUIRE(frames.size() > 20);
  TrackerRun run(bytes_of(hand_tracker()));
  std::uint64_t hash = kFnvOffset;
  std::size_t present = 0;
  for (const Scene& s : frames) {
    const puppet_user_frame user = run.step(s.image(PUPPET_DEPTH_BACKGROUND_REMOVED));
    hash = fingerprint_step(user, run.trace(), hash);
    present += user.user_present;
  }
  std::printf(
      "[measured] golden fingerprint of the hand-built tracker over %s (%zu frames): "
      "0x%016llx (%zu with the user)\n",
      kSequence, frames.size(), static_cast<unsigned long long>(hash), present);
  // The subject stands in every frame of the sequence: so that the hash is not recorded on
  // nonsense, the tracker follows them throughout.
  CHECK(present == frames.size());
  INFO(
      "the tracker's output bits changed: if the change of results is meant, record the "
      "value printed above as kGolden in "
      "tests/runtime/tracker/test_tracker_golden_realdata.cpp and say why in the commit");
  CHECK(hash == kGolden);
}
