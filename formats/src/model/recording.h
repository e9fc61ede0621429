// A stream of user frames: what a Kinect (or a mocap skeleton standing in for one) gives,
// with the labels a dataset or a user attached. This is the in-memory form of puppet's
// recording format (recording/recording_format.h reads and writes it).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "model/geometry.h"
#include "model/joint_sets.h"

namespace puppet::formats {

enum class TrackingState : std::uint8_t { NotTracked = 0, Inferred = 1, Tracked = 2 };

// Camera space, millimetres: right-handed, +Y up, +Z from the sensor toward the user,
// +X toward the sensor's left (so the user's right side has the larger X).
struct UserFrame {
  double time_s = 0;                 // seconds from the recording's start
  std::vector<Vec3> position_mm;     // one per joint of the recording's joint set
  std::vector<TrackingState> state;  // one per joint
};

// A labelled stretch of frames (a dataset's action segment, a repetition).
struct Segment {
  std::string label;
  std::size_t first_frame = 0;  // inclusive
  std::size_t last_frame = 0;   // inclusive
};

struct Recording {
  JointSet joints;                              // a built-in set or a custom one
  std::map<std::string, std::string> metadata;  // e.g. source, dataset, class, subject, repetition
  std::vector<Segment> segments;
  std::vector<UserFrame> frames;
  // Set by the reader when the file ended inside a record: every complete frame before the
  // cut is in `frames`, and `truncated_at_byte` says where the damage starts.
  bool truncated = false;
  std::size_t truncated_at_byte = 0;

  // Throws std::invalid_argument when a frame's arrays don't match the joint set, a time
  // goes backwards, a value is not finite, or a segment lies outside the frames.
  void validate() const;
};

// The recorded frame each frame at a fixed `rate` takes when a recording is replayed as a
// live sensor's frames reach a program that steps at its own rate: frame k (time
// t0 + k / rate, t0 the first frame's time) takes the latest recorded frame at or before its
// time, up to the last frame's time. A 15 fps recording at 30 fps gives each frame twice.
std::vector<std::size_t> replay_order(const Recording& recording, double rate);

}  // namespace puppet::formats
