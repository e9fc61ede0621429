// Benchmark (prints figures, asserts nothing): the live loop's latency, from a sensor frame
// complete to its OSC bundle sent, over a long replay at the sensor's own pace.
//
// The simulated Kinect (kinect/sim) plays a depth file's frames as the camera's USB traffic on
// the replay bus, paced at 125 us a microframe (30 fps), over and over for --seconds; the
// driver assembles and unpacks them on the bus's thread (kinect_depth_source.h) and this
// program's thread runs what `puppet-run MODEL --kinect --tracker T --osc` runs: the tracker,
// the runtime and the OSC sink, to a socket on loopback that a thread drains. Latency is the
// time from the frame's assembly (its host time stamp) to the bundle's send call returning.
// Frames the loop was too slow to take are counted by the source (a short queue, the oldest
// dropped), as incomplete ones are.
//
// With --fast the bus runs as fast as it can for --frames frames: bench.sh runs that under
// callgrind to count each stage's instructions per frame. The frames after the empty room go
// through counted_tracker / counted_runtime / counted_sink (never inlined), so their
// inclusive costs over the counted frames are the stages' own on frames with a person; the
// assembly (FrameAssembler::feed and unpack_depth_11bit, on the bus's thread) costs the same
// on every frame and is divided by the frames assembled.
#include <sys/socket.h>
#include <unistd.h>

#include <netinet/in.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "character_run.h"
#include "io/sensor_feed.h"
#include "io/simulated_sensor_frames.h"
#include "io/tracker_session.h"
#include "kinect/kinect_depth_source.h"
#include "kinect/sim/depth_traffic.h"
#include "kinect/sim/simulated_kinect.h"
#include "usb/replay_bus.h"

namespace cli = puppet::drivers::cli;
namespace io = puppet::drivers::io;
namespace k = puppet::drivers::kinect;
using Clock = std::chrono::steady_clock;

namespace {

struct Args {
  std::string model, tracker, depth;
  double seconds = 20;
  std::uint64_t frames = 0;  // with --fast
  bool fast = false;
};

[[noreturn]] void usage() {
  std::fprintf(stderr,
               "usage: puppet-bench-live MODEL TRACKER DEPTH [--seconds S] "
               "[--fast --frames N]\n");
  std::exit(2);
}

Args parse(int argc, char** argv) {
  Args a;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string s = argv[i];
    if (s == "--seconds" && i + 1 < argc) {
      a.seconds = std::atof(argv[++i]);
    } else if (s == "--frames" && i + 1 < argc) {
      a.frames = std::strtoull(argv[++i], nullptr, 10);
    } else if (s == "--fast") {
      a.fast = true;
    } else if (!s.empty() && s[0] == '-') {
      usage();
    } else {
      positional.push_back(s);
    }
  }
  if (positional.size() != 3 || (a.fast && a.frames == 0) || (!a.fast && !(a.seconds > 0))) usage();
  a.model = positional[0];
  a.tracker = positional[1];
  a.depth = positional[2];
  return a;
}

// The depth file's frames as the camera sends them (an empty room first, MSR's 15 fps frames
// twice each), converted once; played in a loop so a long replay costs no file reading.
std::vector<std::vector<std::uint16_t>> camera_frames(const std::string& depth,
                                                      const k::DepthToMm& table) {
  io::SimulatedSensorFrames frames(depth, table);
  std::vector<std::vector<std::uint16_t>> all;
  std::vector<std::uint16_t> values;
  while (frames.next(values)) all.push_back(values);
  if (!frames.error().empty()) throw std::runtime_error(frames.error());
  return all;
}

// A UDP socket on loopback, drained by a thread of its own, as a renderer would.
class Drain {
 public:
  Drain() {
    socket_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t n = sizeof a;
    if (socket_ < 0 || ::bind(socket_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 ||
        ::getsockname(socket_, reinterpret_cast<sockaddr*>(&a), &n) != 0) {
      throw std::runtime_error("cannot open a UDP socket on loopback");
    }
    port_ = ntohs(a.sin_port);
    timeval tv{0, 100000};
    ::setsockopt(socket_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    thread_ = std::thread([this] {
      char buffer[65536];
      while (!stop_) {
        if (::recv(socket_, buffer, sizeof buffer, 0) > 0) ++received_;
      }
    });
  }
  ~Drain() {
    stop_ = true;
    thread_.join();
    ::close(socket_);
  }
  std::string target() const { return "127.0.0.1:" + std::to_string(port_); }
  std::uint64_t received() const { return received_; }

 private:
  int socket_ = -1, port_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> received_{0};
  std::thread thread_;
};

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

// The counted frames' stages, each a function of its own for callgrind.
__attribute__((noinline)) puppet_user_frame counted_tracker(io::TrackerSession& tracker,
                                                            const io::TrackerInput& depth) {
  return tracker.step(depth);
}
__attribute__((noinline)) void counted_runtime(cli::CharacterRun& run,
                                               const puppet_user_frame& user) {
  run.step(user);
}
__attribute__((noinline)) void counted_sink(cli::CharacterRun& run, std::uint32_t number,
                                            double time_s) {
  run.emit(number, time_s);
}

double ms(Clock::duration d) {
  return std::chrono::duration<double, std::milli>(d).count();
}

}  // namespace

int main(int argc, char** argv) {
  const Args a = parse(argc, argv);
  try {
    Drain drain;
    cli::SinkArgs sinks;
    sinks.osc = drain.target();
    cli::CharacterRun run(a.model, sinks);
    run.open_files(cli::kModelRate);
    io::TrackerSession tracker(a.tracker);

    const k::sim::CameraBehaviour camera;
    const auto frames = std::make_shared<std::vector<std::vector<std::uint16_t>>>(
        camera_frames(a.depth, k::sim::depth_table_of(camera)));
    const std::uint64_t to_send =
        a.fast ? a.frames : static_cast<std::uint64_t>(a.seconds * 30.0 + 0.5);
    // The empty room once (the tracker learns it), then the person's frames over and over.
    const std::size_t lead_in = io::SimulatedSensorFrames::kLeadInFrames;
    if (frames->size() <= lead_in) throw std::runtime_error(a.depth + ": no frames");
    auto supplier = [frames, to_send, lead_in,
                     sent = std::uint64_t{0}](std::vector<std::uint16_t>& values) mutable {
      if (sent == to_send) return false;
      const std::size_t person = frames->size() - lead_in;
      values = sent < lead_in ? (*frames)[sent] : (*frames)[lead_in + (sent - lead_in) % person];
      ++sent;
      return true;
    };
    puppet::drivers::usb::ReplayBus bus;
    puppet::drivers::usb::ReplayOptions pace;
    pace.microframe_us = a.fast ? 0 : 125;
    k::sim::plug_simulated_kinect(bus, std::make_unique<k::sim::FrameTraffic>(supplier, !a.fast),
                                  camera, pace);

    // The source stamps each frame with the time since it opened: taken just before, so a
    // latency here is at most a few microseconds longer than the true one.
    const Clock::time_point opened = Clock::now();
    k::LiveSourceOptions live;
    k::KinectDepthSource source(bus, live);
    io::SensorFeed feed(source);

    std::vector<double> latency_ms;
    latency_ms.reserve(static_cast<std::size_t>(to_send));
    Clock::duration tracking{}, stepping{}, sending{};
    io::TrackerInput depth;
    std::uint64_t taken = 0, dropped = 0, counted = 0;
    for (;;) {
      const io::SourceStatus got = feed.next(depth, std::chrono::milliseconds(500));
      if (got == io::SourceStatus::Ended) break;
      if (got == io::SourceStatus::Timeout) continue;
      // The sensor's frame index: the frames taken and those lost before this one.
      const bool count = taken + dropped + depth.dropped_before >= lead_in;
      const auto number = static_cast<std::uint32_t>(taken);
      const Clock::time_point t0 = Clock::now();
      const puppet_user_frame user = count ? counted_tracker(tracker, depth) : tracker.step(depth);
      const Clock::time_point t1 = Clock::now();
      count ? counted_runtime(run, user) : run.step(user);
      const Clock::time_point t2 = Clock::now();
      count ? counted_sink(run, number, depth.time_s) : run.emit(number, depth.time_s);
      const Clock::time_point t3 = Clock::now();
      counted += count ? 1 : 0;
      tracking += t1 - t0;
      stepping += t2 - t1;
      sending += t3 - t2;
      const auto complete = opened + std::chrono::duration_cast<Clock::duration>(
                                         std::chrono::duration<double>(depth.time_s));
      latency_ms.push_back(ms(t3 - complete));
      dropped += depth.dropped_before;
      ++taken;
    }
    const k::LiveSourceStats stats = source.stats();
    source.stop();
    run.finish();

    const double n = taken == 0 ? 1.0 : static_cast<double>(taken);
    std::printf("live loop: %s, %s, %s\n", a.model.c_str(), a.tracker.c_str(), a.depth.c_str());
    std::printf("frames sent by the camera: %llu (%s)\n", static_cast<unsigned long long>(to_send),
                a.fast ? "as fast as the bus goes" : "30 fps, paced at 125 us a microframe");
    std::printf(
        "frames through the loop: %llu, dropped %llu (incomplete %llu, loop too slow %llu), "
        "bundles received %llu\n",
        static_cast<unsigned long long>(taken), static_cast<unsigned long long>(dropped),
        static_cast<unsigned long long>(stats.assembler.frames_dropped),
        static_cast<unsigned long long>(stats.dropped_slow_consumer),
        static_cast<unsigned long long>(drain.received()));
    std::printf(
        "latency, frame complete -> bundle sent: median %.2f ms, p99 %.2f ms, max %.2f ms\n",
        percentile(latency_ms, 0.5), percentile(latency_ms, 0.99), percentile(latency_ms, 1.0));
    std::printf("per frame on this host: tracker %.3f ms, runtime %.3f ms, sink %.3f ms\n",
                ms(tracking) / n, ms(stepping) / n, ms(sending) / n);
    std::printf("frames assembled: %llu; counted frames (after the empty room): %llu\n",
                static_cast<unsigned long long>(stats.assembler.frames_delivered),
                static_cast<unsigned long long>(counted));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "puppet-bench-live: %s\n", e.what());
    return 1;
  }
  return 0;
}
