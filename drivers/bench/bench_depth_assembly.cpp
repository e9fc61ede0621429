// Benchmark (prints figures, asserts nothing): the CPU cost of turning one depth frame's
// isochronous packets into a frame (header checks + reassembly) and into 11-bit values,
// each as a ratio to a plain memcpy of the frame's 422 400 bytes; then frames per second
// through the whole replay path (replay bus -> camera -> assembler -> unpack -> queue).
#include <chrono>
#include <cstdio>
#include <cstring>
#include <vector>

#include "kinect/depth_bits.h"
#include "kinect/frame_assembler.h"
#include "kinect/kinect_depth_source.h"
#include "kinect/protocol.h"
#include "kinect/sim/depth_traffic.h"
#include "kinect/sim/simulated_kinect.h"
#include "usb/replay_bus.h"

namespace k = puppet::drivers::kinect;
using Clock = std::chrono::steady_clock;

namespace {

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

volatile std::uint32_t g_sink = 0;  // keeps the optimiser from dropping the work

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 300;
  constexpr int kDistinct = 8;  // distinct generated frames, cycled (generation is not timed)
  std::vector<std::vector<k::sim::Packet>> distinct;
  std::uint8_t sequence = 0;
  for (int i = 0; i < kDistinct; ++i) distinct.push_back(k::sim::depth_frame_packets(i, sequence));
  // Cycle them, renumbering the sequence byte (§3: offset 5) so it runs on without gaps.
  std::vector<k::sim::Packet> stream;
  sequence = 0;
  for (int i = 0; i < frames; ++i) {
    for (auto p : distinct[static_cast<std::size_t>(i % kDistinct)]) {
      p[5] = sequence++;
      stream.push_back(std::move(p));
    }
  }

  // 1. memcpy of a frame's bytes: the floor any reassembly is measured against.
  std::vector<std::uint8_t> src(k::kDepth11BitFrameBytes, 0x5A), dst(k::kDepth11BitFrameBytes);
  auto t = Clock::now();
  for (int i = 0; i < frames; ++i) {
    src[static_cast<std::size_t>(i) % src.size()] = static_cast<std::uint8_t>(i);
    std::memcpy(dst.data(), src.data(), src.size());
    g_sink = g_sink + dst[static_cast<std::size_t>(i * 7) % dst.size()];
  }
  const double memcpy_s = seconds_since(t) / frames;

  // 2. packet parsing + frame assembly.
  std::uint64_t delivered = 0;
  k::FrameAssembler assembler(k::depth_11bit_layout(), [&](const k::AssembledFrame& f) {
    ++delivered;
    g_sink = g_sink + f.bytes[f.size / 2];
  });
  t = Clock::now();
  for (const auto& p : stream) assembler.feed(p.data(), p.size());
  const double assemble_s = seconds_since(t) / frames;

  // 3. assembly + 11-bit unpacking.
  std::vector<std::uint16_t> values(k::kDepthPixels);
  k::FrameAssembler unpacking(k::depth_11bit_layout(), [&](const k::AssembledFrame& f) {
    k::unpack_depth_11bit(f.bytes, k::kDepthPixels, values.data());
    g_sink = g_sink + values[12345];
  });
  t = Clock::now();
  for (const auto& p : stream) unpacking.feed(p.data(), p.size());
  const double unpack_s = seconds_since(t) / frames;

  std::printf("depth frame: %zu packets, %zu bytes packed, %d frames timed\n",
              k::kDepthPacketsPerFrame, k::kDepth11BitFrameBytes, frames);
  std::printf("memcpy of the frame's bytes:        %8.1f us/frame   (ratio 1.00)\n", memcpy_s * 1e6);
  std::printf("parse + assemble:                   %8.1f us/frame   (ratio %.2f)  delivered %llu\n",
              assemble_s * 1e6, assemble_s / memcpy_s, static_cast<unsigned long long>(delivered));
  std::printf("parse + assemble + unpack 11-bit:   %8.1f us/frame   (ratio %.2f)\n", unpack_s * 1e6,
              unpack_s / memcpy_s);

  // 4. The whole replay path, unpaced: frames per second a consumer thread receives.
  puppet::drivers::usb::ReplayBus bus;
  k::sim::plug_simulated_kinect(bus, std::make_unique<k::sim::PacketList>(stream));
  k::LiveSourceOptions options;
  options.queue_frames = 64;
  k::KinectDepthSource source(bus, options);
  puppet::drivers::io::DepthFrame frame;
  std::uint64_t received = 0;
  t = Clock::now();
  while (source.next(frame, std::chrono::milliseconds(2000)) ==
         puppet::drivers::io::SourceStatus::Frame) {
    ++received;
  }
  const double replay_s = seconds_since(t);
  const auto stats = source.stats();
  std::printf("replayed stream (bus->camera->assembler->unpack->queue): %llu frames in %.3f s = "
              "%.0f frames/s (dropped %llu, slow consumer %llu)\n",
              static_cast<unsigned long long>(received), replay_s, received / replay_s,
              static_cast<unsigned long long>(stats.assembler.frames_dropped),
              static_cast<unsigned long long>(stats.dropped_slow_consumer));
  return 0;
}
