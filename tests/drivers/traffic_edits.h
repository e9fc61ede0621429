// Building test streams from generated depth frames, and the edits that damage them.
#pragma once

#include <cstdint>
#include <vector>

#include "kinect/frame_assembler.h"
#include "kinect/sim/depth_traffic.h"

namespace puppet::drivers::test {

using kinect::sim::Packet;

// frames[i] = the 242 packets of generator frame i, sequence numbers running on from `first`.
std::vector<std::vector<Packet>> generated_frames(int count, std::uint8_t first_sequence = 0);
std::vector<Packet> flatten(const std::vector<std::vector<Packet>>& frames);

struct Delivered {
  std::vector<std::uint64_t> frames;  // generator frame of each delivered frame
  int mismatches = 0;                 // delivered frames whose values differ from the truth
};

// Feeds `packets` into a fresh depth assembler, checks every delivered frame's values
// against synthetic_depth(), and finishes the stream.
kinect::AssemblerStats assemble(const std::vector<Packet>& packets, Delivered* delivered = nullptr);
// The same over packets held elsewhere (the mutation test edits copies of a few only).
kinect::AssemblerStats assemble(const std::vector<const Packet*>& packets, Delivered* delivered);

}  // namespace puppet::drivers::test
