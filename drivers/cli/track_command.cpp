// `puppet-run track TRACKER DEPTH --out USER.rec|USER.csv`: a depth file (a depth recording
// from `puppet-run kinect record-depth`, or an MSR Action3D depth map file) through the
// skeleton tracker, frame for frame, to a user recording the trainer and `puppet-run MODEL
// RECORDING` read.
#include <cstdio>
#include <memory>
#include <string>

#include "command.h"
#include "core/files.h"
#include "io/tracker_session.h"
#include "recording/recording_csv.h"
#include "recording/recording_format.h"

namespace puppet::drivers::cli {
namespace {

struct TrackArgs {
  std::string tracker, depth, out;
  double mm_per_count = formats::kMsrMillimetresPerCount;
};

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

int run_track(const TrackArgs& a) {
  const bool csv = ends_with(a.out, ".csv");
  if (!csv && !ends_with(a.out, ".rec")) {
    throw std::invalid_argument("--out " + a.out +
                                ": write a recording (.rec) or its CSV form (.csv)");
  }
  formats::check_writable(a.out);
  io::TrackerSession tracker(a.tracker);
  io::DepthFileInput depth(a.depth, a.mm_per_count);
  const formats::Recording r = io::track_depth_file(tracker, depth, a.tracker);
  if (csv) {
    formats::write_recording_csv(a.out, r);
  } else {
    formats::write_recording(a.out, r);
  }
  const io::UserCounts users = io::count_users(r);
  std::printf(
      "%s: %zu depth frames -> %zu user frames, a user in %zu, %.1f joints tracked per frame\n",
      a.out.c_str(), r.frames.size(), r.frames.size(), users.present,
      users.tracked_per_frame(r.frames.size()));
  return 0;
}

}  // namespace

void add_track(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<TrackArgs>();
  CLI::App* t =
      app.add_subcommand("track", "depth file -> user recording, through the skeleton tracker");
  t->add_option("tracker", args->tracker, "a tracker file (puppet-train tracker fit -o)")
      ->required();
  t->add_option("depth", args->depth,
                "a depth recording (.pdepth) or an MSR Action3D depth map (.mat)")
      ->required();
  t->add_option("--out", args->out, "the user recording to write: .rec or .csv")->required();
  t->add_option("--mm-per-count", args->mm_per_count, "MSR depth maps' millimetres per count")
      ->check(CLI::Range(0.1, 100.0));
  t->callback([args, &exit_code] { exit_code = run_track(*args); });
}

}  // namespace puppet::drivers::cli
