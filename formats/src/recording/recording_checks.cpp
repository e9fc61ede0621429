#include "recording/recording_checks.h"

#include <cmath>
#include <set>
#include <stdexcept>

#include "core/text.h"

namespace puppet::formats::recording_rules {

std::string version_problem(unsigned long long major, unsigned long long minor) {
  if (major == kVersionMajor) return "";
  return "recording format version " + std::to_string(major) + "." + std::to_string(minor) +
         " is not supported: this reader reads version " + std::to_string(kVersionMajor) + "." +
         std::to_string(kVersionMinor) + " (and any " + std::to_string(kVersionMajor) + ".x)";
}

std::string string_problem(const std::string& s, const char* what) {
  if (s.size() > kMaxStringBytes) {
    return std::string(what) + " is " + std::to_string(s.size()) + " bytes long (at most " +
           std::to_string(kMaxStringBytes) + ")";
  }
  return "";
}

static bool same_set(const JointSet& a, const JointSet& b) {
  return a.name == b.name && a.names == b.names && a.parents == b.parents && a.mirror == b.mirror;
}

std::string joint_set_problem(const JointSet& joints) {
  const std::size_t n = joints.names.size();
  if (joints.name.empty()) return "the joint set has no name";
  if (auto p = string_problem(joints.name, "the joint set's name"); !p.empty()) return p;
  if (const JointSet* builtin = builtin_joint_set(joints.name)) {
    if (!same_set(joints, *builtin)) {
      return "joint set '" + joints.name + "' differs from the built-in set of that name";
    }
    return "";
  }
  const std::string set = "joint set '" + joints.name + "'";
  if (n == 0 || n > kMaxJoints) {
    return set + " has " + std::to_string(n) + " joints (1 to " + std::to_string(kMaxJoints) +
           " allowed)";
  }
  if (joints.parents.size() != n || joints.mirror.size() != n) {
    return set + " has " + std::to_string(n) + " names but " +
           std::to_string(joints.parents.size()) + " parents and " +
           std::to_string(joints.mirror.size()) + " mirror entries";
  }
  std::set<std::string> seen;
  for (std::size_t i = 0; i < n; ++i) {
    const std::string joint = set + ": joint " + std::to_string(i);
    if (joints.names[i].empty()) return joint + " has no name";
    if (auto p = string_problem(joints.names[i], "a joint name"); !p.empty())
      return joint + ": " + p;
    if (!seen.insert(joints.names[i]).second) {
      return joint + " repeats the name '" + joints.names[i] + "'";
    }
    const int parent = joints.parents[i];
    if (parent < -1 || parent >= static_cast<int>(n) || parent == static_cast<int>(i)) {
      return joint + " has parent " + std::to_string(parent) + ", not -1 or another joint";
    }
    const int mirror = joints.mirror[i];
    if (mirror < 0 || mirror >= static_cast<int>(n) ||
        joints.mirror[static_cast<std::size_t>(mirror)] != static_cast<int>(i)) {
      return joint + " has mirror " + std::to_string(mirror) + ", which does not mirror it back";
    }
  }
  // Parents may have any index, so look for cycles by walking up: a chain longer than n
  // joints has one.
  for (std::size_t i = 0; i < n; ++i) {
    int at = static_cast<int>(i);
    std::size_t steps = 0;
    while (at != -1 && steps <= n) {
      at = joints.parents[static_cast<std::size_t>(at)];
      ++steps;
    }
    if (at != -1) return set + ": joint " + std::to_string(i) + " is on a cycle of parents";
  }
  return "";
}

std::string metadata_problem(const std::map<std::string, std::string>& metadata) {
  for (const auto& [key, value] : metadata) {
    if (key.empty()) return "a metadata key is empty";
    if (auto p = string_problem(key, "a metadata key"); !p.empty()) return p;
    if (auto p = string_problem(value, "a metadata value"); !p.empty()) {
      return "metadata '" + key.substr(0, 40) + "': " + p;
    }
  }
  return "";
}

static bool in_range(double v) {
  return std::isfinite(v) && std::fabs(v) <= kMaxMagnitude;
}

std::string frame_problem(const UserFrame& frame, std::size_t joints, double earliest_time) {
  if (frame.position_mm.size() != joints || frame.state.size() != joints) {
    return "the frame has " + std::to_string(frame.position_mm.size()) + " positions and " +
           std::to_string(frame.state.size()) + " states for a set of " + std::to_string(joints) +
           " joints";
  }
  if (!in_range(frame.time_s)) {
    return "the frame's time " + std::to_string(frame.time_s) + " is not a finite number within " +
           std::to_string(kMaxMagnitude);
  }
  if (frame.time_s < earliest_time) {
    return "time goes backwards: " + std::to_string(frame.time_s) + " s after " +
           std::to_string(earliest_time) + " s";
  }
  for (std::size_t j = 0; j < joints; ++j) {
    const Vec3& p = frame.position_mm[j];
    if (!in_range(p.x) || !in_range(p.y) || !in_range(p.z)) {
      return "joint " + std::to_string(j) + " has a position that is not finite or beyond " +
             std::to_string(kMaxMagnitude) + " mm";
    }
    if (static_cast<unsigned>(frame.state[j]) > static_cast<unsigned>(TrackingState::Tracked)) {
      return "joint " + std::to_string(j) + " has tracking state " +
             std::to_string(static_cast<unsigned>(frame.state[j])) + " (0, 1 or 2 allowed)";
    }
  }
  return "";
}

std::string segment_problem(const Segment& segment, std::size_t frames) {
  if (auto p = string_problem(segment.label, "a segment label"); !p.empty()) return p;
  if (segment.first_frame > segment.last_frame || segment.last_frame >= frames) {
    return "segment '" + segment.label.substr(0, 40) + "' [" + std::to_string(segment.first_frame) +
           ", " + std::to_string(segment.last_frame) + "] lies outside the " +
           std::to_string(frames) + " frames";
  }
  return "";
}

std::string recording_problem(const Recording& recording) {
  if (auto p = joint_set_problem(recording.joints); !p.empty()) return p;
  if (auto p = metadata_problem(recording.metadata); !p.empty()) return p;
  for (std::size_t f = 0; f < recording.frames.size(); ++f) {
    const double earliest = f > 0 ? recording.frames[f - 1].time_s : -HUGE_VAL;
    if (auto p = frame_problem(recording.frames[f], recording.joints.size(), earliest);
        !p.empty()) {
      return "frame " + std::to_string(f) + ": " + p;
    }
  }
  for (const Segment& s : recording.segments) {
    if (auto p = segment_problem(s, recording.frames.size()); !p.empty()) return p;
  }
  return "";
}

void require(const std::string& problem) {
  if (!problem.empty()) throw std::invalid_argument(problem);
}

}  // namespace puppet::formats::recording_rules
