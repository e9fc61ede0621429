// The joint map: which joint of a source skeleton (a mocap BVH) stands in for each joint of
// a target joint set (Kinect v1). A tiny text format, one entry per line:
//
//   # Bandai Namco actors as a Kinect v1 user
//   HandLeft  = Hand_L
//   ElbowLeft = LowerArm_L
//
// "target = source"; '#' starts a comment; blank lines are ignored; names are trimmed and
// may hold inner spaces but not '=', ',' or '#'. Several entries may share a line separated
// by commas, so the same parser reads a command-line string "HandLeft=lhand,ElbowLeft=...".
// A target appears at most once; several targets may share one source joint.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace puppet::formats {

struct JointNameMap {
  std::vector<std::pair<std::string, std::string>> entries;  // (target, source), in order

  const std::string* source_of(std::string_view target) const;     // nullptr when unmapped
  void set(const std::string& target, const std::string& source);  // replaces an entry
  bool operator==(const JointNameMap& o) const { return entries == o.entries; }
};

// Throws FormatError(file, line, reason) on a malformed entry or a repeated target.
JointNameMap parse_joint_map(std::string_view text, const std::string& file_for_errors);
JointNameMap read_joint_map(const std::string& path);

std::string format_joint_map(const JointNameMap& map);  // one "target = source" per line
void write_joint_map(const std::string& path, const JointNameMap& map);

}  // namespace puppet::formats
