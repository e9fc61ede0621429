// The tracker's cost per frame, for callgrind (prints figures; not a test):
//
//   valgrind --tool=callgrind --toggle-collect=puppet_tracker_step build/tests/bench_tracker
//
// counts the instructions of puppet_tracker_step alone over the frames it runs; divide by
// the frame count it prints. The forest: 3 trees of depth 20 (random splits to depth 12,
// then splits every sample follows to the 20th node, so each sample walks 20 nodes per tree),
// 5 votes per leaf, probes within 500 mm; the default settings (2048 samples, 512 votes per
// joint). The frame: a room (floor, wall) and a person of 64 x 128 pixels at 2 m, so the
// sampling grid of stride 2 meets exactly 2048 of their pixels; the first 30 frames learn
// the background and are run before the counted ones with the collection off, unless
// `--learning` is given.
#include <cstdio>
#include <cstring>

#include "tracker_fixtures.h"

using namespace puppet;
using namespace puppet::test::tracker;

int main(int argc, char** argv) {
  const bool learning = argc > 1 && std::strcmp(argv[1], "--learning") == 0;
  const int frames = 20;
  const TrackerContents c = random_forest(3, 20, 5, 500, 2024);
  const puppet::test::ModelBytes file = bytes_of(c);
  std::size_t bytes = 0;
  if (puppet_tracker_workspace_size(file.data(), file.size(), &bytes) != PUPPET_OK) return 1;
  puppet::test::ModelBytes workspace(bytes);
  puppet_tracker* t = nullptr;
  if (puppet_tracker_init(workspace.data(), bytes, file.data(), file.size(), &t) != PUPPET_OK) {
    return 1;
  }
  const Scene empty = room();
  puppet_user_frame user;
  if (learning) {
    for (int i = 0; i < c.settings.background_frames; ++i) {
      const puppet_depth_image image = empty.image();
      puppet_tracker_step(t, &image, &user);
    }
    std::printf("learning frames: %d\n", c.settings.background_frames);
    return 0;
  }
  // Not counted: puppet_tracker_reset is outside --toggle-collect, and the learning frames
  // run through a second tracker's steps would be; so learn with the same tracker first and
  // subtract nothing: callgrind's total over the run minus a --learning run.
  for (int i = 0; i < c.settings.background_frames; ++i) {
    const puppet_depth_image image = empty.image();
    puppet_tracker_step(t, &image, &user);
  }
  std::uint32_t samples = 0;
  for (int i = 0; i < frames; ++i) {
    Scene s = room();
    s.box(128 + (i & 1), 56, 191 + (i & 1), 183, 2000);
    const puppet_depth_image image = s.image();
    if (puppet_tracker_step(t, &image, &user) != PUPPET_OK) return 1;
    puppet_tracker_trace trace;
    puppet_tracker_trace_get(t, &trace);
    samples += trace.sampled_pixels;
  }
  std::printf(
      "frames with the person: %d (after %d learning), samples per frame: %u, workspace "
      "%zu bytes\n",
      frames, c.settings.background_frames, samples / frames, bytes);
  return 0;
}
