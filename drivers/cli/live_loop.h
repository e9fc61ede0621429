// The live loop: depth frames from a feed (a depth file, a sensor: io/depth_feed.h) through
// the tracker (io/tracker_session.h) to what takes the users (the puppet runtime and its
// sinks, or a recording), one user per depth frame, until the feed ends or Ctrl-C.
// `puppet-run MODEL --depth DEPTH`, `puppet-run MODEL --kinect` and `puppet-run kinect record`
// are this loop over different feeds and takers.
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

// What the loop hands each tracked depth frame to.
class TrackedFrameSink {
 public:
  virtual ~TrackedFrameSink() = default;
  // Depth frame `number` (from 0) of the feed, `time_s` after its first frame (never less
  // than the frame before's), and the user the tracker found in it. `slot` is the frame's
  // place on the feed's own frame clock: `number` plus every frame the feed lost before it
  // (a sensor's frames come 1 / nominal_fps apart, so slot / fps is a time without the host
  // clock's jitter).
  virtual void take(const puppet_user_frame& user, std::uint64_t number, std::uint64_t slot,
                    double time_s) = 0;
  // True when the sink wants no more frames: the loop ends as at the feed's end.
  virtual bool done() const { return false; }
  // After the last frame, interrupted or not: an interrupted run ends as a finished one.
  virtual void finish() = 0;
  // What the status line shows in its class column ("" for none).
  virtual std::string status() const = 0;
};

struct LiveResult {
  std::uint64_t frames = 0;          // depth frames taken, each one output frame
  std::uint64_t dropped = 0;         // frames the feed lost on the way (a sensor's)
  std::uint64_t with_user = 0;       // frames in which the tracker found a user
  std::uint64_t tracked_joints = 0;  // joints tracked, summed over the frames
  int steps_per_frame = 1;
  double tracker_ms = 0;  // puppet_tracker_step alone, per frame
  bool interrupted = false;
  bool feed_ended = false;  // the feed had no more frames (not stopped by Ctrl-C, a frame
                            // limit or the sink)
  std::string end_reason;   // why the feed ended
};

// The runtime steps at the model's rate (30 fps): a feed at a lower nominal rate (MSR
// Action3D's 15 fps) steps it round(30 / fps) times per depth frame on the frame's user, as
// a replay at the model's rate would, and the last step goes out.
int steps_per_depth_frame(double nominal_fps);

// The loop itself: every frame of the feed through the tracker to `sink`.
LiveResult run_tracked_loop(io::DepthFeed& feed, io::TrackerSession& tracker,
                            TrackedFrameSink& sink, const LiveOptions& options,
                            const std::atomic<bool>& stop);

// The loop to the runtime and its sinks: each frame's user stepped steps_per_frame times and
// the last step emitted as output frame `number` at the frame's time.
LiveResult run_live_loop(io::DepthFeed& feed, io::TrackerSession& tracker, CharacterRun& run,
                         const LiveOptions& options, const std::atomic<bool>& stop);

// The loop's summary lines on stdout, then the run's (classes, sinks).
void print_live_summary(const LiveResult& r, double fps, const CharacterRun& run);

}  // namespace puppet::drivers::cli
