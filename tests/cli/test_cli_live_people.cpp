// The live loop with people coming and going, on real depth: a scene composed from two MSR
// Action3D people into a depth recording (the driver's own format, as `kinect record-depth`
// writes it) — an empty room, person A walks in, person B joins beside A, both leave, B comes
// back alone — run through `puppet-run track` (where the tracked person is) and
// `puppet-run MODEL --depth --osc` (what the character does), as a kiosk would see it.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "io/depth_recording.h"
#include "io/simulated_sensor_frames.h"
#include "io/tracker_input.h"
#include "kinect/depth_to_mm.h"
#include "kinect/protocol.h"
#include "kinect/sim/simulated_kinect.h"
#include "osc_decode.h"
#include "osc_receiver.h"
#include "recording/recording_format.h"
#include "run_inputs.h"
#include "test_paths.h"
#include "tiny_model.h"
#include "tiny_tracker.h"

using namespace puppet;
using puppet::test::run_tool;
namespace io = puppet::drivers::io;
namespace osc = puppet::drivers::test;

namespace {

// The scene's stretches, in frames at 30 fps.
constexpr int kEmpty = 45;  // the room alone: the tracker learns it in its first 30 frames
constexpr int kAlone = 60;  // A walks in
constexpr int kBoth = 60;   // B stands beside A
constexpr int kGone = 45;   // nobody
constexpr int kBack = 60;   // B alone
constexpr int kFrames = kEmpty + kAlone + kBoth + kGone + kBack;
constexpr int kShiftColumns = 110;  // B's place: about a metre to A's side at their distance

std::vector<io::TrackerInput> frames_of(const std::string& relative) {
  io::DepthFileInput file(test::shared_data(relative));
  std::vector<io::TrackerInput> frames;
  io::TrackerInput f;
  while (file.next(f)) frames.push_back(f);
  REQUIRE(!frames.empty());
  REQUIRE(frames[0].width == 320);
  return frames;
}

// The nearer reading of a and b per pixel (0 is none); b shifted right by `shift` columns.
io::TrackerInput nearer_of(const io::TrackerInput& a, const io::TrackerInput& b, int shift) {
  io::TrackerInput out = a;
  for (int row = 0; row < a.height; ++row) {
    for (int col = 0; col < a.width; ++col) {
      const int from = col - shift;
      if (from < 0) continue;
      const std::uint16_t vb = b.pixels[static_cast<std::size_t>(row * b.width + from)];
      std::uint16_t& v = out.pixels[static_cast<std::size_t>(row * a.width + col)];
      if (vb != 0 && (v == 0 || vb < v)) v = vb;
    }
  }
  return out;
}

// Writes the scene as a depth recording of the simulated camera's raw values.
std::string write_scene(const std::string& dir) {
  const std::vector<io::TrackerInput> a = frames_of("depth/msr-action3d/a01_s01_e01_sdepth.mat");
  const std::vector<io::TrackerInput> b = frames_of("depth/msr-action3d/a05_s02_e01_sdepth.mat");
  io::TrackerInput empty = a[0];
  std::fill(empty.pixels.begin(), empty.pixels.end(), 0);

  io::DepthRecordingInfo info;
  info.to_mm = drivers::kinect::sim::depth_table_of(drivers::kinect::sim::CameraBehaviour{});
  info.device = "composed by test_cli_live_people";
  const std::vector<std::uint16_t> raw_for_mm = drivers::kinect::raw_for_mm_table(info.to_mm);
  const std::string path = dir + "/scene.pdepth";
  io::DepthRecordingWriter writer(path, info);
  for (int f = 0; f < kFrames; ++f) {
    const io::TrackerInput& person_a = a[static_cast<std::size_t>(f) % a.size()];
    const io::TrackerInput& person_b = b[static_cast<std::size_t>(f) % b.size()];
    io::TrackerInput scene = empty;
    if (f >= kEmpty && f < kEmpty + kAlone) scene = person_a;
    if (f >= kEmpty + kAlone && f < kEmpty + kAlone + kBoth)
      scene = nearer_of(person_a, person_b, kShiftColumns);
    if (f >= kFrames - kBack) scene = nearer_of(empty, person_b, kShiftColumns);
    io::DepthFrame frame;
    frame.width = drivers::kinect::kDepthWidth;
    frame.height = drivers::kinect::kDepthHeight;
    io::to_camera_values(scene, raw_for_mm, frame.raw);
    frame.host_time_s = f / 30.0;
    frame.number = static_cast<std::uint64_t>(f);
    writer.write(frame);
  }
  writer.close();
  return path;
}

double mean_hip_x(const formats::Recording& r, int first, int last) {
  double sum = 0;
  int n = 0;
  for (int f = first; f < last; ++f) {
    const formats::UserFrame& u = r.frames[static_cast<std::size_t>(f)];
    if (u.state[0] == formats::TrackingState::NotTracked) continue;
    sum += u.position_mm[0].x;
    ++n;
  }
  REQUIRE(n > 0);
  return sum / n;
}

bool present(const formats::UserFrame& u) {
  return std::any_of(u.state.begin(), u.state.end(), [](formats::TrackingState s) {
    return s != formats::TrackingState::NotTracked;
  });
}

}  // namespace

TEST_CASE("people come and go: picked up, kept against a second person, let go, eased out") {
  const std::string dir = test::scratch_dir("cli_live_people");
  const std::string tracker = test::small_real_tracker("cli_live_people_tracker");
  const std::string scene = write_scene(dir);

  // Where the tracked person is, frame by frame.
  const std::string users = dir + "/users.rec";
  const test::RunResult track = run_tool("puppet-run", {"track", tracker, scene, "--out", users});
  INFO(track.out << track.err);
  REQUIRE(track.exit_code == 0);
  const formats::Recording r = formats::read_recording(users);
  REQUIRE(r.frames.size() == static_cast<std::size_t>(kFrames));

  // Nobody in the empty room; A picked up within a few frames of walking in.
  for (int f = 0; f < kEmpty; ++f) CHECK_FALSE(present(r.frames[static_cast<std::size_t>(f)]));
  int picked = kEmpty;
  while (picked < kEmpty + kAlone && !present(r.frames[static_cast<std::size_t>(picked)])) ++picked;
  INFO("A picked up at frame " << picked);
  CHECK(picked <= kEmpty + 3);

  // B beside A does not take the puppet: the user stays where A is, a metre from B.
  const double a_x = mean_hip_x(r, kEmpty + 10, kEmpty + kAlone);
  const double b_x = mean_hip_x(r, kFrames - kBack + 20, kFrames);
  INFO("A's hip centre at x " << a_x << " mm, B's " << b_x << " mm");
  REQUIRE(std::fabs(b_x - a_x) > 700);
  for (int f = kEmpty + kAlone; f < kEmpty + kAlone + kBoth; ++f) {
    const formats::UserFrame& u = r.frames[static_cast<std::size_t>(f)];
    INFO("frame " << f << " with both");
    REQUIRE(present(u));
    CHECK(std::fabs(u.position_mm[0].x - a_x) < 300);
  }

  double worst_a = 0;
  for (int f = kEmpty + kAlone; f < kEmpty + kAlone + kBoth; ++f)
    worst_a =
        std::max(worst_a, std::fabs(r.frames[static_cast<std::size_t>(f)].position_mm[0].x - a_x));
  std::printf(
      "[measured] A picked up at frame %d (walked in at %d); A at x %.0f mm, B at %.0f mm; "
      "with both, the user at most %.0f mm from A\n",
      picked, kEmpty, a_x, b_x, worst_a);

  // Both gone: the user goes within the tracker's lost frames (half a second), and stays gone.
  int gone = kEmpty + kAlone + kBoth;
  while (gone < kFrames - kBack && present(r.frames[static_cast<std::size_t>(gone)])) ++gone;
  INFO("let go at frame " << gone);
  CHECK(gone <= kEmpty + kAlone + kBoth + 16);
  for (int f = gone; f < kFrames - kBack; ++f)
    CHECK_FALSE(present(r.frames[static_cast<std::size_t>(f)]));
  std::printf("[measured] both left at frame %d, the user let go at frame %d\n",
              kEmpty + kAlone + kBoth, gone);
  // B coming back alone is picked up as the new user.
  CHECK(present(r.frames[static_cast<std::size_t>(kFrames - kBack + 5)]));

  // The character: driven while A is there (the tiny model's ears follow the elbows), eased
  // out after A has gone (never rising until B arrives, down to nothing), driven again by B.
  const std::string model = test::write_model_file(dir, test::tiny_model(), "tiny.puppet");
  test::OscReceiver receiver;
  const test::RunResult run = run_tool(
      "puppet-run", {model, "--depth", scene, "--tracker", tracker, "--osc", receiver.target()});
  const std::vector<test::OscReceiver::Datagram> got = test::split_stream(receiver.stop()).frames;
  INFO(run.out << run.err);
  REQUIRE(run.exit_code == 0);
  REQUIRE(got.size() == static_cast<std::size_t>(kFrames));
  std::vector<double> drive;
  for (const auto& d : got) {
    for (const osc::OscMessage& m : osc::decode_osc_bundle(d.bytes).messages)
      if (m.address == "/puppet/drive") drive.push_back(std::get<float>(m.args.at(0)));
  }
  REQUIRE(drive.size() == got.size());
  const auto most = [&](int first, int last) {
    return *std::max_element(drive.begin() + first, drive.begin() + last);
  };
  CHECK(most(0, kEmpty) == 0.0);
  CHECK(most(kEmpty, kEmpty + kAlone + kBoth) == Approx(1.0));
  for (int f = gone; f < kFrames - kBack; ++f) CHECK(drive[f] <= drive[f - 1]);
  CHECK(drive[kFrames - kBack - 1] == 0.0);
  CHECK(most(kFrames - kBack, kFrames) > 0.5);
}
