// What `puppet-run kinect record` and `kinect mimic` share: a take is the Kinect's depth
// through the tracker (the live loop, live_loop.h, over kinect_feed.h) into user frames, after
// a countdown, written as one user recording the trainer reads. Here are the refusals made
// before the sensor starts, the countdown's announcements, the sensor and tracker opened and
// run under Ctrl-C, the recording's joint set and metadata, and the summary printed.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/tracker_session.h"
#include "kinect_feed.h"
#include "live_loop.h"
#include "model/recording.h"

namespace CLI {
class App;
}

namespace puppet::drivers::cli {

// The options every take's subcommand has: --simulate DEPTH and --mm-per-count MM.
struct SimulateArgs {
  std::string depth;
  double mm_per_count = formats::kMsrMillimetresPerCount;
  void add_to(CLI::App& subcommand);
  // `kinect`'s options with the simulated Kinect playing `depth` when it is given.
  KinectOptions apply(KinectOptions kinect) const;
};

// A number of seconds from the command line: finite, at most a day, above 0 (or 0 when
// `zero_ok`); std::invalid_argument naming the option otherwise, so it ends with exit 1.
double parse_seconds(const char* option, const std::string& text, bool zero_ok);

// Refuses (std::invalid_argument, before any frame) an output that is not a user recording
// (.rec) or whose folder cannot be written, and a label the format would refuse.
void check_take_output(const std::string& out, const std::string& label, const char* command);

// The countdown announced on stderr: "recording in N s" at its first frame and once a second
// after, N rounded up.
class Countdown {
 public:
  Countdown(double seconds, double fps);
  double seconds() const { return seconds_; }
  std::uint64_t frames() const { return frames_; }
  // True while frame `index` (from the take's start) is in the countdown; announces it.
  bool running(std::uint64_t index) const;
  // Seconds left at frame `index` of the countdown, rounded up (what the announcement says).
  std::uint64_t seconds_left(std::uint64_t index) const;

 private:
  double seconds_;
  std::uint64_t frames_, fps_;
};

// The tracker and the Kinect for one take, opened at construction (a missing tracker file, no
// Kinect, no permission: refused before any frame).
class KinectTake {
 public:
  KinectTake(const KinectOptions& kinect, const std::string& tracker_path);

  double fps() { return kinect_.feed().nominal_fps(); }
  // The loop into `sink` until it is done, the feed ends or Ctrl-C; the sensor is stopped.
  LiveResult run(TrackedFrameSink& sink, const LiveOptions& options = {});
  // The take's recording: the Kinect v1 set, the source, tracker and rate as metadata.
  formats::Recording recording(std::vector<formats::UserFrame> frames);
  // After the file is written: the sensor's counts and how the take ended (KinectFeed).
  void finish(const LiveResult& r) const { kinect_.finish(r); }

 private:
  KinectOptions options_;
  std::string tracker_path_;
  io::TrackerSession tracker_;
  KinectFeed kinect_;
};

// "PATH: N frames, S s, after a C s countdown (F frames not recorded); a user in U, J joints
// tracked per frame", then one line per segment.
void print_take(const formats::Recording& r, const std::string& path, const Countdown& countdown);

}  // namespace puppet::drivers::cli
