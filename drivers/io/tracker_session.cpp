#include "io/tracker_session.h"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "core/files.h"
#include "model/joint_sets.h"

namespace puppet::drivers::io {

TrackerSession::TrackerSession(const std::string& tracker_path) : path_(tracker_path) {
  const std::string bytes = formats::read_file(tracker_path);
  file_bytes_ = bytes.size();
  file_words_.assign((bytes.size() + 7) / 8, 0);
  std::memcpy(file_words_.data(), bytes.data(), bytes.size());
  if (puppet_tracker_check(file_words_.data(), file_bytes_, &info_) != PUPPET_OK) {
    throw std::runtime_error(tracker_path + ": not a usable tracker file: " + info_.message);
  }
  workspace_.assign((info_.workspace_bytes + 7) / 8, 0);
  const puppet_status s = puppet_tracker_init(workspace_.data(), workspace_.size() * 8,
                                              file_words_.data(), file_bytes_, &tracker_);
  if (s != PUPPET_OK) throw std::runtime_error(tracker_path + ": " + puppet_status_message(s));
}

puppet_user_frame TrackerSession::step(const TrackerInput& depth) {
  const puppet_depth_image image = depth.image();
  puppet_user_frame out{};
  const puppet_status s = puppet_tracker_step(tracker_, &image, &out);
  if (s != PUPPET_OK) {
    throw std::runtime_error("the tracker refused a " + std::to_string(depth.width) + " x " +
                             std::to_string(depth.height) +
                             " depth frame: " + puppet_status_message(s));
  }
  return out;
}

void TrackerSession::reset() {
  puppet_tracker_reset(tracker_);
}

formats::UserFrame user_frame_of(const puppet_user_frame& frame, double time_s) {
  formats::UserFrame f;
  f.time_s = time_s;
  f.position_mm.resize(PUPPET_USER_JOINTS);
  f.state.assign(PUPPET_USER_JOINTS, formats::TrackingState::NotTracked);
  if (!frame.user_present) return f;
  for (std::size_t j = 0; j < PUPPET_USER_JOINTS; ++j) {
    f.position_mm[j] = {static_cast<double>(frame.position_mm[j][0]),
                        static_cast<double>(frame.position_mm[j][1]),
                        static_cast<double>(frame.position_mm[j][2])};
    const std::uint8_t s = frame.tracking[j];
    f.state[j] = s == PUPPET_TRACKED    ? formats::TrackingState::Tracked
                 : s == PUPPET_INFERRED ? formats::TrackingState::Inferred
                                        : formats::TrackingState::NotTracked;
  }
  return f;
}

UserCounts count_users(const formats::Recording& r) {
  UserCounts c;
  for (const formats::UserFrame& f : r.frames) {
    bool any = false;
    for (formats::TrackingState s : f.state) {
      any = any || s != formats::TrackingState::NotTracked;
      c.tracked += s == formats::TrackingState::Tracked ? 1 : 0;
    }
    c.present += any ? 1 : 0;
  }
  return c;
}

formats::Recording track_depth_file(TrackerSession& tracker, DepthFileInput& depth,
                                    const std::string& tracker_path) {
  formats::Recording r;
  r.joints = formats::kinect_v1();
  r.metadata["source"] = depth.path();
  r.metadata["tracker"] = tracker_path;
  r.metadata["fps_nominal"] = std::to_string(depth.nominal_fps());
  tracker.reset();
  TrackerInput frame;
  double last = -1;
  while (depth.next(frame)) {
    // A recording's times never go backwards (a host clock step would make them).
    const double t = std::max(frame.time_s, last);
    r.frames.push_back(user_frame_of(tracker.step(frame), t));
    last = t;
  }
  return r;
}

}  // namespace puppet::drivers::io
