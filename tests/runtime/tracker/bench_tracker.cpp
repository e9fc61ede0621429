// The tracker's cost per frame, for callgrind (prints figures; not a test):
//
//   valgrind --tool=callgrind --toggle-collect=counted_step build/tests/bench_tracker [CASE]
//
// counts the instructions of the counted frames' puppet_tracker_step calls alone (the
// frames that learn the background go through puppet_tracker_step directly, outside the
// collection); divide by the frame count it prints. It prints the fingerprint of the
// counted frames' outputs too (fingerprint_step, tracker_fixtures.h): a change that means to
// cut the cost alone keeps it. The cases:
//
//   (none)                   the worst case: a forest of 3 trees in which every sample walks
//                            20 nodes (random splits to depth 12, then splits every sample
//                            follows), 5 votes per leaf, probes within 500 mm; the default
//                            settings (1024 samples, 512 votes per joint); a room (floor,
//                            wall) learned over its background frames, then 20 frames with a
//                            person of 48 x 192 pixels at 2 m (the grid of stride 3 meets
//                            exactly 1024 of their pixels: every sample the cap allows)
//   --raw11                  the same frames as the Kinect v1's driver delivers them: 640 x
//                            480 raw 11-bit disparity, through the file's nominal table
//   --file TRACKER           the same room and person with a trained tracker file
//   --file TRACKER --msr MAT 20 frames of an MSR Action3D depth map (5 mm per count,
//                            PUPPET_DEPTH_BACKGROUND_REMOVED), from frame 10 or --from N
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "core/files.h"
#include "tracker/open_tracker.h"
#include "tracker_fixtures.h"

using namespace puppet;
using namespace puppet::test::tracker;
using puppet::test::ModelBytes;

// What callgrind counts (--toggle-collect=counted_step): not inlined, so it has a name.
extern "C" __attribute__((noinline)) puppet_status counted_step(puppet_tracker* t,
                                                                const puppet_depth_image* image,
                                                                puppet_user_frame* user) {
  return puppet_tracker_step(t, image, user);
}

namespace {

constexpr int kFrames = 20;

struct Args {
  std::string file, msr;
  int from = 10;
  bool raw11 = false;
};

bool parse(int argc, char** argv, Args* a) {
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    if (k == "--raw11") {
      a->raw11 = true;
      continue;
    }
    if (i + 1 >= argc) return false;
    if (k == "--file") {
      a->file = argv[++i];
    } else if (k == "--msr") {
      a->msr = argv[++i];
    } else if (k == "--from") {
      a->from = std::stoi(argv[++i]);
    } else {
      return false;
    }
  }
  return a->msr.empty() || (!a->file.empty() && !a->raw11);
}

ModelBytes tracker_bytes(const Args& a) {
  if (a.file.empty()) return bytes_of(random_forest(3, 20, 5, 500, 2024));
  const std::string s = formats::read_file(a.file);
  return ModelBytes(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
}

// The frames to count, in millimetres, and their flags.
std::vector<Scene> counted_frames(const Args& a, std::uint16_t* flags) {
  std::vector<Scene> frames;
  if (a.msr.empty()) {
    *flags = 0;
    for (int i = 0; i < kFrames; ++i) {
      Scene s = room();
      s.box(128 + (i & 1), 24, 175 + (i & 1), 215, 2000);
      frames.push_back(s);
    }
    return frames;
  }
  *flags = PUPPET_DEPTH_BACKGROUND_REMOVED;
  return msr_scenes(a.msr, a.from, kFrames);
}

}  // namespace

int main(int argc, char** argv) {
  Args a;
  if (!parse(argc, argv, &a)) {
    std::fprintf(stderr,
                 "usage: bench_tracker [--raw11] [--file TRACKER [--msr DEPTH.mat [--from N]]]\n");
    return 2;
  }
  const ModelBytes file = tracker_bytes(a);
  puppet_tracker_info info{};
  if (puppet_tracker_check(file.data(), file.size(), &info) != PUPPET_OK) {
    std::fprintf(stderr, "the tracker is refused: %s\n", info.message);
    return 1;
  }
  ModelBytes workspace(info.workspace_bytes);
  puppet_tracker* t = nullptr;
  if (puppet_tracker_init(workspace.data(), workspace.size(), file.data(), file.size(), &t) !=
      PUPPET_OK) {
    return 1;
  }
  rtk::TrackerView view;
  rtk::Problem problem;
  if (!rtk::open_tracker(file.data(), file.size(), &view, &problem)) return 1;
  std::uint16_t flags = 0;
  const std::vector<Scene> frames = counted_frames(a, &flags);
  // Each frame as the case delivers it: the scene's millimetres, or its raw disparity.
  std::vector<RawScene> raw;
  for (std::size_t f = 0; a.raw11 && f < frames.size(); ++f) {
    raw.push_back(raw11_doubled(frames[f], view.depth_table));
  }
  puppet_user_frame user;
  int learning = 0;
  if (!(flags & PUPPET_DEPTH_BACKGROUND_REMOVED)) {
    const Scene empty = room();
    const RawScene empty_raw = raw11_doubled(empty, view.depth_table);
    for (; learning < view.settings->background_frames; ++learning) {
      const puppet_depth_image image = a.raw11 ? empty_raw.image() : empty.image();
      puppet_tracker_step(t, &image, &user);
    }
  }
  std::uint64_t samples = 0, present = 0, outputs = kFnvOffset;
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const puppet_depth_image image = a.raw11 ? raw[f].image(flags) : frames[f].image(flags);
    if (counted_step(t, &image, &user) != PUPPET_OK) return 1;
    puppet_tracker_trace trace;
    puppet_tracker_trace_get(t, &trace);
    outputs = fingerprint_step(user, trace, outputs);
    samples += trace.sampled_pixels;
    present += user.user_present;
  }
  std::printf(
      "counted frames: %zu (after %d learning), with the user: %llu, samples per frame: "
      "%llu, file %u bytes, workspace %u bytes, outputs 0x%016llx\n",
      frames.size(), learning, static_cast<unsigned long long>(present),
      static_cast<unsigned long long>(frames.empty() ? 0 : samples / frames.size()),
      info.file_bytes, info.workspace_bytes, static_cast<unsigned long long>(outputs));
  return 0;
}
