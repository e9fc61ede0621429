// A tracker file run by the runtime (puppet/tracker.h) for puppet-run: the file read and
// checked, a workspace of the size it asks for, one user frame per depth frame, and the
// runtime's user frame as the data model's (for recordings and sinks).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "io/tracker_input.h"
#include "model/recording.h"
#include "puppet/tracker.h"

namespace puppet::drivers::io {

class TrackerSession {
 public:
  // Throws std::runtime_error with the runtime's message when the file is refused.
  explicit TrackerSession(const std::string& tracker_path);
  TrackerSession(const TrackerSession&) = delete;
  TrackerSession& operator=(const TrackerSession&) = delete;

  // One frame through the tracker; throws std::runtime_error when the runtime refuses the
  // image (a size or format it does not take).
  puppet_user_frame step(const TrackerInput& depth);
  void reset();
  const puppet_tracker_info& info() const { return info_; }
  const puppet_tracker* tracker() const { return tracker_; }

 private:
  std::string path_;
  std::vector<std::uint64_t> file_words_;  // the file, 8-byte aligned as the runtime asks
  std::size_t file_bytes_ = 0;
  std::vector<std::uint64_t> workspace_;
  puppet_tracker_info info_{};
  puppet_tracker* tracker_ = nullptr;
};

// The runtime's user frame as the data model's, at time `time_s`: positions in mm, states;
// nobody present: every joint not tracked at the origin.
formats::UserFrame user_frame_of(const puppet_user_frame& frame, double time_s);

}  // namespace puppet::drivers::io

namespace puppet::drivers::io {

// A tracked recording's frames with a user (a joint tracked or inferred) and its joints
// tracked, summed over the frames: what `track` and `kinect record` print.
struct UserCounts {
  std::size_t present = 0, tracked = 0;
  double tracked_per_frame(std::size_t frames) const {
    return frames == 0 ? 0.0 : static_cast<double>(tracked) / static_cast<double>(frames);
  }
};
UserCounts count_users(const formats::Recording& r);

// Every frame of a depth file through the tracker, from a fresh start: the user frames as a
// Kinect v1 recording at the depth's own times (metadata: "source", "tracker").
formats::Recording track_depth_file(TrackerSession& tracker, DepthFileInput& depth,
                                    const std::string& tracker_path);

}  // namespace puppet::drivers::io
