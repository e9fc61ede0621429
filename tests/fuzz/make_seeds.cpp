// fuzz_seeds OUT: writes the live path's fuzz seeds into OUT/<target>/, each made by the
// project's own writers and simulators (scripts/fuzz.sh runs it before the fuzzers):
//   fuzz_kinect_stream    the simulated camera's depth packets (kinect/sim), and small-layout
//                         streams of whole frames, in stream_input.h's form
//   fuzz_depth_recording  recordings by io::DepthRecordingWriter, whole and cut
//   fuzz_msr_depth        the MAT v5 fixtures of tests/formats/depth (plain, compressed, both
//                         byte orders); scripts/fuzz.sh adds the real files where they are
//   fuzz_tracker          trackers by the trainer's writer (tests/runtime/tracker's fixtures)
//   fuzz_kinect_control   the simulated camera's and motor's replies to run_controls

#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "control_script.h"
#include "core/files.h"
#include "io/depth_recording.h"
#include "kinect/iso_packet.h"
#include "kinect/protocol.h"
#include "kinect/sim/depth_traffic.h"
#include "kinect/sim/simulated_kinect.h"
#include "mat_fixture.h"
#include "stream_input.h"
#include "tracker_fixtures.h"

namespace {

namespace fs = std::filesystem;
namespace kinect = puppet::drivers::kinect;
namespace usb = puppet::drivers::usb;
namespace io = puppet::drivers::io;
using Bytes = std::vector<std::uint8_t>;

fs::path g_out;

void seed(const std::string& target, const std::string& name, const void* bytes, std::size_t n) {
  fs::create_directories(g_out / target);
  puppet::formats::write_file_atomic((g_out / target / name).string(),
                                     std::string_view(static_cast<const char*>(bytes), n));
}
void seed(const std::string& target, const std::string& name, const Bytes& bytes) {
  seed(target, name, bytes.data(), bytes.size());
}

// --- fuzz_kinect_stream

void put_packet(Bytes& out, const Bytes& packet, bool synthesized) {
  puppet::fuzz::put_stream_word(out, static_cast<std::uint16_t>(packet.size()));
  const std::size_t n =
      synthesized ? std::min(packet.size(), kinect::kPacketHeaderBytes) : packet.size();
  out.insert(out.end(), packet.begin(), packet.begin() + static_cast<std::ptrdiff_t>(n));
}

// Two frames of the simulated camera, sequence numbers wrapping between them.
void camera_stream_seed() {
  Bytes out{puppet::fuzz::kStreamSynthesized | puppet::fuzz::kStreamCameraLayout};
  std::uint8_t sequence = 200;
  for (std::uint64_t frame = 0; frame < 2; ++frame) {
    for (const auto& p : kinect::sim::depth_frame_packets(frame, sequence))
      put_packet(out, p, true);
  }
  seed("fuzz_kinect_stream", "camera-two-frames", out);
}

// Frames of 3 packets of 8, 8 and 5 data bytes; a zero-length packet, a video packet and a
// restart between them.
void small_stream_seed(bool synthesized) {
  Bytes out{static_cast<std::uint8_t>(synthesized ? puppet::fuzz::kStreamSynthesized : 0), 7, 2, 4};
  std::uint8_t sequence = 0;
  for (std::uint32_t frame = 0; frame < 3; ++frame) {
    for (std::uint8_t i = 0; i < 3; ++i) {
      kinect::PacketHeader h;
      h.stream = kinect::kStreamDepth;
      h.position = i == 0 ? kinect::kPositionStart
                          : (i == 2 ? kinect::kPositionEnd : kinect::kPositionMiddle);
      h.sequence = sequence++;
      h.timestamp = 1000 * frame + i;
      Bytes p(kinect::kPacketHeaderBytes + (i == 2 ? 5 : 8));
      kinect::write_packet_header(h, p.data());
      for (std::size_t k = kinect::kPacketHeaderBytes; k < p.size(); ++k) {
        p[k] = static_cast<std::uint8_t>(k * 37 + frame);
      }
      put_packet(out, p, synthesized);
    }
    put_packet(out, {}, synthesized);
    if (frame == 0) {
      Bytes video(kinect::kPacketHeaderBytes + 8);
      kinect::PacketHeader h;
      h.stream = kinect::kStreamVideo;
      h.position = kinect::kPositionStart;
      kinect::write_packet_header(h, video.data());
      put_packet(out, video, synthesized);
    }
    if (frame == 1) puppet::fuzz::put_stream_word(out, puppet::fuzz::kStreamFinish);
  }
  seed("fuzz_kinect_stream", synthesized ? "small-synthesized" : "small-raw", out);
}

// --- fuzz_depth_recording

void recording_seed(const std::string& name, int width, int height, int frames,
                    std::size_t cut_by) {
  const fs::path tmp = g_out / ".tmp.pdepth";
  io::DepthRecordingInfo info;
  info.width = width;
  info.height = height;
  info.to_mm = kinect::depth_table_fallback();
  info.device = "Kinect for Xbox 360 (model 1414)";
  info.serial = "A00365A10512044A";
  io::DepthRecordingWriter writer(tmp.string(), info);
  for (int f = 0; f < frames; ++f) {
    io::DepthFrame frame;
    frame.width = width;
    frame.height = height;
    frame.number = static_cast<std::uint64_t>(f);
    frame.device_timestamp = 5000 + 10000u * static_cast<std::uint32_t>(f);
    frame.host_time_s = f / 30.0;
    frame.dropped_before = f == 1 ? 1 : 0;
    for (int i = 0; i < width * height; ++i) {
      frame.raw.push_back(static_cast<std::uint16_t>((i * 31 + f * 7) % 2048));
    }
    writer.write(frame);
  }
  writer.close();
  std::string bytes = puppet::formats::read_file(tmp.string());
  fs::remove(tmp);
  bytes.resize(bytes.size() - cut_by);
  seed("fuzz_depth_recording", name, bytes.data(), bytes.size());
}

// --- fuzz_kinect_control

// A device of the replay bus's kind (a DeviceModel answers its transfers) that writes down
// each reply in control_script.h's form.
class RecordingDevice : public usb::Device {
 public:
  RecordingDevice(usb::DeviceModel& model, usb::DeviceInfo info, Bytes& script)
      : model_(model), info_(std::move(info)), script_(script) {}
  const usb::DeviceInfo& info() const override { return info_; }
  void claim_interface(int, int) override {}
  std::size_t control_out(const usb::ControlSetup& setup, const std::uint8_t* data,
                          std::size_t length, unsigned) override {
    Bytes copy(data, data + length);
    return model_.control(setup, copy.data(), length);
  }
  std::size_t control_in(const usb::ControlSetup& setup, std::uint8_t* data, std::size_t length,
                         unsigned) override {
    const std::size_t n = model_.control(setup, data, length);
    script_.push_back(0);
    puppet::fuzz::put_stream_word(script_, static_cast<std::uint16_t>(n));
    script_.insert(script_.end(), data, data + n);
    return n;
  }
  int max_iso_packet_size(std::uint8_t) override { return 1920; }
  std::unique_ptr<usb::IsoStream> start_iso(const usb::IsoConfig&,
                                            usb::IsoHandler& handler) override {
    return puppet::fuzz::idle_iso_stream(handler);
  }
  std::string serial() override { return model_.serial(); }

 private:
  usb::DeviceModel& model_;
  usb::DeviceInfo info_;
  Bytes& script_;
};

void control_seed(const std::string& name, std::uint8_t model, kinect::sim::CameraBehaviour b) {
  kinect::sim::SimulatedCamera camera(std::make_unique<kinect::sim::DepthTrafficGenerator>(1), b);
  kinect::sim::SimulatedMotor motor;
  motor.tilt_half_degrees = -9;
  Bytes script{model};
  RecordingDevice motor_device(motor, {}, script);
  puppet::fuzz::run_controls(std::make_unique<RecordingDevice>(camera, usb::DeviceInfo{}, script),
                             static_cast<kinect::Model>(model), motor_device);
  seed("fuzz_kinect_control", name, script);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_seeds OUT\n";
    return 2;
  }
  g_out = argv[1];
  camera_stream_seed();
  small_stream_seed(false);
  small_stream_seed(true);

  recording_seed("small", 4, 3, 3, 0);
  recording_seed("wider-cut", 16, 12, 2, 100);

  namespace mat = puppet::test::mat;
  for (int k = 0; k < 4; ++k) {
    const std::string bytes = mat::fixture_file(k & 1, k & 2);
    seed("fuzz_msr_depth", std::string(k & 1 ? "compressed" : "plain") + (k & 2 ? "-be" : "-le"),
         bytes.data(), bytes.size());
  }

  namespace tf = puppet::test::tracker;
  const auto tracker_seed = [](const std::string& name, const tf::TrackerContents& c) {
    const puppet::test::ModelBytes b = tf::bytes_of(c);
    seed("fuzz_tracker", name, b.data(), b.size());
  };
  tracker_seed("hand", tf::hand_tracker());
  tracker_seed("forest-2x4", tf::random_forest(2, 4, 3, 400, 5));
  tracker_seed("forest-1x7", tf::random_forest(1, 7, 2, 300, 9));

  control_seed("1414", 0, {});
  kinect::sim::CameraBehaviour b1473;
  b1473.bcd_device = 0x0200;
  b1473.fixed_params_bytes = kinect::kFixedParamsBytes1473;
  control_seed("1473", 1, b1473);
  kinect::sim::CameraBehaviour slow;
  slow.not_ready_polls = 2;
  slow.stale_reply_first = true;
  control_seed("1414-slow-stale", 0, slow);
  std::cout << "fuzz_seeds: seeds in " << g_out.string() << "\n";
  return 0;
}
