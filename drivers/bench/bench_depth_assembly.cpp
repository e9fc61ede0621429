// Benchmark (prints figures, asserts nothing): the CPU cost of turning one depth frame's
// isochronous packets into a frame (header checks + reassembly) and into 11-bit values,
// each as a ratio to the floor any reassembly has: copying the same packets' payload bytes,
// from the same received buffers in the same order, into one frame buffer and nothing else.
// Both sides read a stream far larger than any cache (300 frames are 127 MB of packets), so
// they pay the same trips to memory; a copy of one hot 422 400-byte buffer is printed as a
// reference only, it is not what the driver could ever do. Then frames per second through
// the whole replay path (replay bus -> camera -> assembler -> unpack -> queue).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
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

// Every pass is run this often, interleaved, and each side's median run counts: on a shared
// machine other programs' memory traffic slows whole runs, and the median kept the ratios
// within a few percent from one invocation to the next where the best runs did not.
constexpr int kRuns = 15;

volatile std::uint32_t g_sink = 0;  // keeps the optimiser from dropping the work

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

// Seconds per frame of each run of one pass.
struct Timing {
  std::vector<double> runs;
  double best() const { return *std::min_element(runs.begin(), runs.end()); }
  double median() const {
    std::vector<double> s = runs;
    std::sort(s.begin(), s.end());
    return s[s.size() / 2];
  }
};

void print_line(const char* what, const Timing& t, const Timing& floor, const char* tail) {
  std::printf("%-42s %8.1f us/frame   (ratio %.2f)  best %.1f us%s\n", what, t.median() * 1e6,
              t.median() / floor.median(), t.best() * 1e6, tail);
}

}  // namespace

int main(int argc, char** argv) {
  const int frames = argc > 1 ? std::atoi(argv[1]) : 300;
  if (frames <= 0) return 2;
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
  std::size_t stream_bytes = 0;
  for (const auto& p : stream) stream_bytes += p.size();

  // The floor: each packet's payload to the next place in the frame, nothing checked.
  std::vector<std::uint8_t> frame(k::kDepth11BitFrameBytes);
  const auto copy_payloads = [&] {
    std::size_t at = 0;
    for (const auto& p : stream) {
      const std::size_t n = std::min(p.size() - k::kPacketHeaderBytes, frame.size() - at);
      std::memcpy(frame.data() + at, p.data() + k::kPacketHeaderBytes, n);
      at += n;
      if (at == frame.size()) {
        g_sink = g_sink + frame[frame.size() / 2];
        at = 0;
      }
    }
  };

  // Reference only: one hot buffer copied again and again (cache to cache).
  std::vector<std::uint8_t> hot(k::kDepth11BitFrameBytes, 0x5A);
  const auto copy_hot = [&] {
    for (int i = 0; i < frames; ++i) {
      hot[static_cast<std::size_t>(i) % hot.size()] = static_cast<std::uint8_t>(i);
      std::memcpy(frame.data(), hot.data(), hot.size());
      g_sink = g_sink + frame[static_cast<std::size_t>(i * 7) % frame.size()];
    }
  };

  std::uint64_t delivered = 0;
  k::FrameAssembler assembler(k::depth_11bit_layout(), [&](const k::AssembledFrame& f) {
    ++delivered;
    g_sink = g_sink + f.bytes[f.size / 2];
  });
  // finish() ends each run, as a stream restart would: the next run's sequence numbers do not
  // continue this one's.
  const auto assemble = [&] {
    for (const auto& p : stream) assembler.feed(p.data(), p.size());
    assembler.finish();
  };

  std::vector<std::uint16_t> values(k::kDepthPixels);
  k::FrameAssembler unpacking(k::depth_11bit_layout(), [&](const k::AssembledFrame& f) {
    k::unpack_depth_11bit(f.bytes, k::kDepthPixels, values.data());
    g_sink = g_sink + values[12345];
  });
  const auto assemble_unpack = [&] {
    for (const auto& p : stream) unpacking.feed(p.data(), p.size());
    unpacking.finish();
  };

  // Interleaved, so a burst of other work on the machine hits every pass alike.
  Timing floor, hot_copy, assembled, unpacked;
  const std::vector<std::pair<Timing*, std::function<void()>>> passes = {
      {&floor, copy_payloads},
      {&hot_copy, copy_hot},
      {&assembled, assemble},
      {&unpacked, assemble_unpack}};
  for (int run = 0; run < kRuns; ++run) {
    for (const auto& pass : passes) {
      const auto t = Clock::now();
      pass.second();
      pass.first->runs.push_back(seconds_since(t) / frames);
    }
  }

  std::printf(
      "depth frame: %zu packets, %zu bytes packed, %d frames timed (%.0f MB of packets), "
      "median of %d runs\n",
      k::kDepthPacketsPerFrame, k::kDepth11BitFrameBytes, frames, stream_bytes / 1e6, kRuns);
  print_line("copy of the packets' payloads (floor):", floor, floor, "");
  print_line("memcpy of one hot buffer (reference only):", hot_copy, floor, "");
  char tail[64];
  std::snprintf(tail, sizeof tail, "  delivered %llu",
                static_cast<unsigned long long>(delivered / kRuns));
  print_line("parse + assemble:", assembled, floor, tail);
  std::snprintf(tail, sizeof tail, "  (%s kernel)",
                k::to_string(k::unpack_kernels_available().back()));
  print_line("parse + assemble + unpack 11-bit:", unpacked, floor, tail);

  // Each kernel alone on one packed frame in cache, interleaved like the passes above: what a
  // CPU without the fastest kernel would pay.
  const std::vector<k::UnpackKernel> kernels = k::unpack_kernels_available();
  std::vector<Timing> alone(kernels.size());
  for (int run = 0; run < kRuns; ++run) {
    for (std::size_t n = 0; n < kernels.size(); ++n) {
      const auto t = Clock::now();
      for (int i = 0; i < frames; ++i) {
        k::unpack_depth_11bit_with(kernels[n], frame.data(), k::kDepthPixels, values.data());
        g_sink = g_sink + values[static_cast<std::size_t>(i) % values.size()];
      }
      alone[n].runs.push_back(seconds_since(t) / frames);
    }
  }
  for (std::size_t n = 0; n < kernels.size(); ++n) {
    std::printf("unpack 11-bit alone, %-8s kernel, hot:  %8.1f us/frame   best %.1f us\n",
                k::to_string(kernels[n]), alone[n].median() * 1e6, alone[n].best() * 1e6);
  }

  // The whole replay path, unpaced: frames per second a consumer thread receives.
  puppet::drivers::usb::ReplayBus bus;
  k::sim::plug_simulated_kinect(bus, std::make_unique<k::sim::PacketList>(stream));
  k::LiveSourceOptions options;
  options.queue_frames = 64;
  k::KinectDepthSource source(bus, options);
  puppet::drivers::io::DepthFrame received_frame;
  std::uint64_t received = 0;
  const auto t = Clock::now();
  while (source.next(received_frame, std::chrono::milliseconds(2000)) ==
         puppet::drivers::io::SourceStatus::Frame) {
    ++received;
  }
  const double replay_s = seconds_since(t);
  const auto stats = source.stats();
  std::printf(
      "replayed stream (bus->camera->assembler->unpack->queue): %llu frames in %.3f s = "
      "%.0f frames/s (dropped %llu, slow consumer %llu)\n",
      static_cast<unsigned long long>(received), replay_s, received / replay_s,
      static_cast<unsigned long long>(stats.assembler.frames_dropped),
      static_cast<unsigned long long>(stats.dropped_slow_consumer));
  return 0;
}
