// The live loop: depth frames from a feed (a depth file, a sensor: io/depth_feed.h) through
// the tracker (io/tracker_session.h) and the puppet runtime to every sink, one output frame
// per depth frame, until the feed ends or Ctrl-C. `puppet-run MODEL --depth DEPTH` and
// `puppet-run MODEL --kinect` are this loop over different feeds.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

#include "character_run.h"
#include "io/depth_feed.h"
#include "io/tracker_session.h"

namespace puppet::drivers::cli {

struct LiveOptions {
  bool realtime = false;         // a file's frames sent at their own times (a sensor paces itself)
  std::uint64_t max_frames = 0;  // 0: until the feed ends
};

struct LiveResult {
  std::uint64_t frames = 0;          // depth frames taken, each one output frame
  std::uint64_t dropped = 0;         // frames the feed lost on the way (a sensor's)
  std::uint64_t with_user = 0;       // frames in which the tracker found a user
  std::uint64_t tracked_joints = 0;  // joints tracked, summed over the frames
  int steps_per_frame = 1;
  double tracker_ms = 0;  // puppet_tracker_step alone, per frame
  bool interrupted = false;
  std::string end_reason;  // why the feed ended; "" when stopped first
};

// The runtime steps at the model's rate (30 fps): a feed at a lower nominal rate (MSR
// Action3D's 15 fps) steps it round(30 / fps) times per depth frame on the frame's user, as
// a replay at the model's rate would, and the last step goes out.
int steps_per_depth_frame(double nominal_fps);

LiveResult run_live_loop(io::DepthFeed& feed, io::TrackerSession& tracker, CharacterRun& run,
                         const LiveOptions& options, const std::atomic<bool>& stop);

// The loop's summary lines on stdout, then the run's (classes, sinks).
void print_live_summary(const LiveResult& r, double fps, const CharacterRun& run);

}  // namespace puppet::drivers::cli
