// The tracker file's one writer (models/TRACKER-FORMAT.md): the trainer's fitted forest, as
// the runtime's own records (runtime/src/tracker/tracker_format.h), into the file's bytes
// (the container's header, section table, padding and CRC-32, written by the runtime's
// container code), and onto disk all or nothing.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "export/model_bytes.h"
#include "tracker/tracker_format.h"

namespace puppet::trainer::tracker {

namespace rtk = rt::tracker;

// Everything a tracker file holds, section by section, in the records the runtime reads.
struct TrackerContents {
  rtk::TrackerSettings settings{};
  std::vector<rtk::TrackerJoint> joints;  // 20, Kinect v1 order
  std::vector<rtk::TreeEntry> trees;      // back to back
  std::vector<rtk::TreeNode> nodes;       // each tree in preorder
  std::vector<rtk::TreeLeaf> leaves;
  std::vector<rtk::JointVote> votes;
  std::vector<std::uint16_t> depth_table;  // 2048: raw 11-bit value -> mm
};

// The file's bytes, the sections in id order. Nothing is checked but the container's limits
// (throws std::invalid_argument past 16 sections or 16 MiB): tests make wrong files with it.
ModelBytes tracker_file_bytes(const TrackerContents& contents);

// Writes the file through formats::write_file_atomic, after the runtime has opened the bytes
// (puppet_tracker_check): a file the runtime refuses is never written, and the refusal is
// thrown as std::invalid_argument with the runtime's message.
void write_tracker_file(const std::string& path, const TrackerContents& contents);

}  // namespace puppet::trainer::tracker
