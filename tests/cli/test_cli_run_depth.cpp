// puppet-run MODEL --depth DEPTH --tracker TRACKER: the live loop over real MSR Action3D depth,
// run as a user runs it (a tracker trained by puppet-train, the tiny model), to a receiver on
// loopback. Every depth frame gives one bundle, in
// order, none dropped, each holding what the CSV of the same run holds; the older spelling
// (MODEL DEPTH --tracker) is the same loop; Ctrl-C ends a run with its files written whole;
// --realtime paces at the file's 15 fps; bad input is refused before any output.
#include <catch2/catch.hpp>

#include <signal.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "core/files.h"
#include "core/text.h"
#include "depth/depth_maps.h"
#include "osc_decode.h"
#include "osc_receiver.h"
#include "run_inputs.h"
#include "test_paths.h"
#include "tiny_model.h"
#include "tiny_tracker.h"

using namespace puppet;
using puppet::test::run_tool;
namespace fs = std::filesystem;
namespace osc = puppet::drivers::test;

namespace {

// 3.6 s of "high arm wave" (a01), 54 frames at 15 fps.
const char* const kDepth = "depth/msr-action3d/a01_s01_e01_sdepth.mat";

struct Inputs {
  std::string dir, model, tracker, depth;
  std::size_t frames = 0;
};

// The tiny model, the tiny tracker and a real depth file: the runtime gets its user from
// the tracker, not from a file.
Inputs inputs(const std::string& name) {
  Inputs in;
  in.tracker = test::tiny_tracker("cli_run_depth_tracker");
  in.dir = test::scratch_dir(name);
  in.model = test::write_model_file(in.dir, test::tiny_model(), "tiny.puppet");
  in.depth = test::shared_data(kDepth);
  in.frames = formats::read_msr_depth_mat(in.depth).frame_count();
  return in;
}

// The rows after the header, each its own string (the lines are views of the file's text).
std::vector<std::string> csv_rows(const std::string& path) {
  const std::string text = formats::read_file(path);
  const std::vector<formats::TextLine> lines = formats::split_lines(text);
  REQUIRE(!lines.empty());
  std::vector<std::string> rows;
  for (std::size_t i = 1; i < lines.size(); ++i) rows.emplace_back(lines[i].text);
  return rows;
}

double number(std::string_view field) {
  return formats::parse_number(field, formats::Location::at_line("motion.csv", 0), "a value");
}

}  // namespace

TEST_CASE("puppet-run MODEL --depth: one bundle per depth frame, in order, as the CSV has it") {
  const Inputs in = inputs("cli_run_depth");
  REQUIRE(in.frames == 54);
  test::OscReceiver receiver;
  const std::string csv = in.dir + "/motion.csv";
  const test::RunResult run =
      run_tool("puppet-run", {in.model, "--depth", in.depth, "--tracker", in.tracker, "--osc",
                              receiver.target(), "--out", csv});
  const std::vector<test::OscReceiver::Datagram> got = test::split_stream(receiver.stop()).frames;
  INFO(run.out << run.err);
  REQUIRE(run.exit_code == 0);
  CHECK_THAT(run.out, Catch::Contains("54 depth frames at 15 fps -> 54 frames (2 runtime steps "
                                      "each)"));
  // 3.6 s of frames: the skeleton before frames 0, 15, 30 and 45.
  CHECK_THAT(run.out, Catch::Contains("osc: " + receiver.target() +
                                      ", 58 bundles sent (54 frames, 4 skeleton descriptions)\n"));
  CHECK_THAT(run.out, Catch::Contains(", 0 frames dropped"));

  const std::vector<std::string> rows = csv_rows(csv);
  REQUIRE(rows.size() == in.frames);
  REQUIRE(got.size() == in.frames);  // every depth frame, none dropped, none twice
  for (std::size_t f = 0; f < in.frames; ++f) {
    INFO("frame " << f);
    const std::vector<std::string_view> row = formats::split_fields(rows[f], ',');
    const std::vector<osc::OscMessage> m = osc::decode_osc_bundle(got[f].bytes).messages;
    // frame, the tiny model's 5 joints, root, class, class_index, blend, blend_index, drive
    REQUIRE(m.size() == 5 + 7);
    CHECK(m[0].address == "/puppet/frame");
    CHECK(std::get<std::int32_t>(m[0].args.at(0)) == static_cast<std::int32_t>(f));  // in order
    CHECK(std::get<float>(m[0].args.at(1)) == Approx(f / 15.0).margin(1e-6));  // the file's times
    CHECK(number(row[1]) == Approx(f / 15.0).margin(1e-6));
    for (std::size_t j = 0; j < 5; ++j) {
      for (std::size_t c = 0; c < 4; ++c) {
        CHECK(std::fabs(std::get<float>(m[1 + j].args.at(c)) - number(row[6 + 4 * j + c])) < 1e-7);
      }
    }
  }
  // The tracker found the person, and the character moved with them.
  CHECK_THAT(run.out, !Catch::Contains("a user in 0 frames"));
  std::set<std::string> poses;
  for (const std::string& row : rows) poses.insert(row.substr(row.find(',', row.find(',') + 1)));
  CHECK(poses.size() > 10);

  // The same chain by the other road: `puppet-run track` writes the tracker's users as a
  // recording, and its replay at 30 fps steps the runtime twice on each 15 fps frame, as the
  // loop does; so the loop's frame i is the replay's frame 2i + 1 (the replay ends after one
  // step on the last frame, whose time ends it).
  const std::string user = in.dir + "/user.rec";
  REQUIRE(run_tool("puppet-run", {"track", in.tracker, in.depth, "--out", user}).exit_code == 0);
  const std::string replayed = in.dir + "/replayed.csv";
  REQUIRE(run_tool("puppet-run", {in.model, user, "--out", replayed}).exit_code == 0);
  const std::vector<std::string> replay = csv_rows(replayed);
  REQUIRE(replay.size() == 2 * in.frames - 1);
  for (std::size_t f = 0; f + 1 < in.frames; ++f) {
    INFO("frame " << f);
    const std::vector<std::string_view> a = formats::split_fields(rows[f], ',');
    const std::vector<std::string_view> b = formats::split_fields(replay[2 * f + 1], ',');
    REQUIRE(a.size() == b.size());
    for (std::size_t c = 2; c < a.size(); ++c) CHECK(a[c] == b[c]);  // class, root, rotations
  }
}

TEST_CASE("puppet-run MODEL DEPTH --tracker is the same loop as --depth") {
  const Inputs in = inputs("cli_run_depth_spelling");
  const test::RunResult a =
      run_tool("puppet-run", {in.model, "--depth", in.depth, "--tracker", in.tracker, "--out",
                              in.dir + "/a.csv", "--classes", in.dir + "/a-classes.csv"});
  const test::RunResult b =
      run_tool("puppet-run", {in.model, in.depth, "--tracker", in.tracker, "--out",
                              in.dir + "/b.csv", "--classes", in.dir + "/b-classes.csv"});
  INFO(a.out << a.err << b.out << b.err);
  REQUIRE(a.exit_code == 0);
  REQUIRE(b.exit_code == 0);
  CHECK(formats::read_file(in.dir + "/a.csv") == formats::read_file(in.dir + "/b.csv"));
  CHECK(formats::read_file(in.dir + "/a-classes.csv") ==
        formats::read_file(in.dir + "/b-classes.csv"));
  CHECK(csv_rows(in.dir + "/a-classes.csv").size() == in.frames);
}

TEST_CASE("puppet-run MODEL --depth --realtime: the file's 15 fps; Ctrl-C ends it whole") {
  const Inputs in = inputs("cli_run_depth_realtime");
  const std::string csv = in.dir + "/motion.csv";
  test::OscReceiver receiver;
  // Interrupted once 20 frames have gone out (1.3 s in at 15 fps), well before the 54th: 22
  // datagrams, with the skeleton descriptions before frames 0 and 15.
  bool came = false;
  const test::RunResult run = run_tool("puppet-run",
                                       {in.model, "--depth", in.depth, "--tracker", in.tracker,
                                        "--osc", receiver.target(), "--out", csv, "--realtime"},
                                       [&](int pid) {
                                         came = receiver.wait_for(22, 60);
                                         ::kill(pid, SIGINT);
                                       });
  const std::vector<test::OscReceiver::Datagram> got = test::split_stream(receiver.stop()).frames;
  INFO(run.out << run.err);
  REQUIRE(came);
  REQUIRE(run.exit_code == 0);
  CHECK_THAT(run.err, Catch::Contains("interrupted after "));
  REQUIRE(got.size() >= 20);
  REQUIRE(got.size() < in.frames);
  // Frame k left k / 15 s after frame 0, never before; the kernel stamps each arrival.
  for (std::size_t k = 1; k < got.size(); ++k) {
    INFO("frame " << k);
    CHECK(got[k].arrived_s - got[0].arrived_s > static_cast<double>(k - 1) / 15);
  }
  // The file holds every frame that went out, and it parses to its last row.
  const std::vector<std::string> rows = csv_rows(csv);
  CHECK(rows.size() == got.size());
  CHECK(formats::split_fields(rows.back(), ',').size() == 6 + 4 * 5);
  CHECK_THAT(run.out, Catch::Contains(std::to_string(got.size()) + " depth frames at 15 fps"));
}

TEST_CASE("puppet-run MODEL --depth: refused arguments and input, no output written") {
  const Inputs in = inputs("cli_run_depth_refused");
  const std::string csv = in.dir + "/motion.csv";

  const test::RunResult no_tracker =
      run_tool("puppet-run", {in.model, "--depth", in.depth, "--out", csv});
  CHECK(no_tracker.exit_code != 0);
  CHECK_THAT(no_tracker.err, Catch::Contains("--tracker TRACKER"));

  const test::RunResult both = run_tool("puppet-run", {in.model, in.depth, "--depth", in.depth,
                                                       "--tracker", in.tracker, "--out", csv});
  CHECK(both.exit_code != 0);
  CHECK_THAT(both.err, Catch::Contains("give RECORDING or --depth DEPTH, not both"));

  // A tracker file that is not one, and depth that is not depth: exit 1, the file named.
  const test::RunResult bad_tracker =
      run_tool("puppet-run", {in.model, "--depth", in.depth, "--tracker", in.model, "--out", csv});
  CHECK(bad_tracker.exit_code == 1);
  CHECK_THAT(bad_tracker.err, Catch::Contains(in.model + ": not a usable tracker file"));
  const std::string text = in.dir + "/notes.txt";
  formats::write_file_atomic(text, "not depth\n");
  const test::RunResult bad_depth =
      run_tool("puppet-run", {in.model, "--depth", text, "--tracker", in.tracker, "--out", csv});
  CHECK(bad_depth.exit_code == 1);
  CHECK_THAT(bad_depth.err, Catch::StartsWith("puppet-run: " + text));
  for (const test::RunResult* r : {&no_tracker, &both, &bad_tracker, &bad_depth}) {
    CHECK(r->out.empty());
  }
  CHECK_FALSE(fs::exists(csv));
}

TEST_CASE("puppet-run MODEL --kinect --simulate DEPTH: the live path from USB packets") {
  const Inputs in = inputs("cli_run_kinect_simulated");
  const std::string csv = in.dir + "/motion.csv";
  test::OscReceiver receiver;
  // The simulated camera sends an empty room for 60 frames (MSR's background is cut), then
  // each 15 fps frame twice at 30 fps, as 242 isochronous packets a frame, paced at 125 us a
  // microframe as on a high-speed bus; the driver assembles, unpacks and queues them.
  const test::RunResult run =
      run_tool("puppet-run", {in.model, "--kinect", "--simulate", in.depth, "--tracker", in.tracker,
                              "--osc", receiver.target(), "--out", csv});
  const std::vector<test::OscReceiver::Datagram> got = test::split_stream(receiver.stop()).frames;
  INFO(run.out << run.err);
  REQUIRE(run.exit_code == 0);
  const std::size_t sensor_frames = 60 + 2 * in.frames;
  CHECK_THAT(run.out, Catch::Contains(std::to_string(sensor_frames) + " depth frames at 30 fps"));
  CHECK_THAT(run.out, Catch::Contains(", 0 frames dropped\n"));
  CHECK_THAT(
      run.out,
      Catch::Contains("sensor: 0 frames dropped incomplete, 0 for a slow loop, 0 packets lost"));
  // The tracker saw the person in the file's frames and nobody in the empty room.
  CHECK_THAT(run.out, Catch::Contains("a user in " + std::to_string(2 * in.frames) + " frames"));

  const std::vector<std::string> rows = csv_rows(csv);
  CHECK(rows.size() == sensor_frames);
  REQUIRE(got.size() == sensor_frames);  // every sensor frame, none dropped, none twice
  double last_time = -1;
  for (std::size_t f = 0; f < got.size(); ++f) {
    INFO("frame " << f);
    const std::vector<osc::OscMessage> m = osc::decode_osc_bundle(got[f].bytes).messages;
    REQUIRE(m.size() == 12);
    CHECK(std::get<std::int32_t>(m[0].args.at(0)) == static_cast<std::int32_t>(f));  // in order
    const double t = std::get<float>(m[0].args.at(1));  // the host clock at assembly
    CHECK(t > last_time);
    last_time = t;
  }
  // Paced as the sensor is: 30 frames a second of host time (the bus's clock), never faster;
  // late by what a loaded machine (sanitizers, parallel tests) costs the bus's thread at most.
  CHECK(last_time > (sensor_frames - 2) / 30.0);
  CHECK(last_time < 1.5 * (sensor_frames - 1) / 30.0 + 1.0);
}

TEST_CASE("puppet-run MODEL --kinect: refused arguments and a bad depth file to simulate") {
  const Inputs in = inputs("cli_run_kinect_refused");
  const std::string csv = in.dir + "/motion.csv";
  const test::RunResult no_kinect = run_tool(
      "puppet-run", {in.model, "--simulate", in.depth, "--tracker", in.tracker, "--out", csv});
  CHECK(no_kinect.exit_code != 0);
  CHECK_THAT(no_kinect.err, Catch::Contains("--simulate DEPTH goes with --kinect"));
  const test::RunResult with_depth =
      run_tool("puppet-run",
               {in.model, "--kinect", "--depth", in.depth, "--tracker", in.tracker, "--out", csv});
  CHECK(with_depth.exit_code != 0);
  CHECK_THAT(with_depth.err, Catch::Contains("--kinect takes no RECORDING or --depth"));
  const test::RunResult no_tracker =
      run_tool("puppet-run", {in.model, "--kinect", "--simulate", in.depth, "--out", csv});
  CHECK(no_tracker.exit_code != 0);
  CHECK_THAT(no_tracker.err, Catch::Contains("--kinect: --tracker TRACKER"));
  const std::string text = in.dir + "/notes.txt";
  formats::write_file_atomic(text, "not depth\n");
  const test::RunResult bad_depth =
      run_tool("puppet-run",
               {in.model, "--kinect", "--simulate", text, "--tracker", in.tracker, "--out", csv});
  CHECK(bad_depth.exit_code == 1);
  CHECK_THAT(bad_depth.err, Catch::StartsWith("puppet-run: " + text));
  CHECK_FALSE(fs::exists(csv));
}

namespace {

// One bundle's frame number, time, drive and joint rotations (w x y z), in the skeleton's order.
struct SentFrame {
  std::int32_t number = 0;
  double time_s = 0, drive = 0;
  std::vector<std::array<double, 4>> joints;
};

SentFrame sent_frame(const std::vector<std::uint8_t>& bytes) {
  SentFrame f;
  for (const osc::OscMessage& m : osc::decode_osc_bundle(bytes).messages) {
    if (m.address == "/puppet/frame") {
      f.number = std::get<std::int32_t>(m.args.at(0));
      f.time_s = std::get<float>(m.args.at(1));
    } else if (m.address == "/puppet/drive") {
      f.drive = std::get<float>(m.args.at(0));
    } else if (m.address.rfind("/puppet/joint/", 0) == 0) {
      std::array<double, 4> q{};
      for (std::size_t i = 0; i < 4; ++i) q[i] = std::get<float>(m.args.at(i));
      f.joints.push_back(q);
    }
  }
  return f;
}

// The angle between two unit quaternions, in radians.
double turn_between(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  const double dot = std::fabs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return 2.0 * std::acos(std::min(1.0, dot));
}

}  // namespace

TEST_CASE("puppet-run MODEL --kinect: unplugged mid-run, the character eases out and back in") {
  Inputs in = inputs("cli_run_kinect_unplug");
  // A tracker whose arms are tracked, so the tiny model follows the person (its ears read the
  // elbows): the ease out and back in are then visible in /puppet/drive.
  in.tracker = test::small_real_tracker("cli_run_kinect_unplug_tracker");
  test::OscReceiver receiver;
  // The simulated cable comes out after sensor frame 100 (60 of an empty room, then 40 of the
  // person) and goes back in a second later; the camera then starts its traffic anew: 60
  // frames of the room and the file's 54 frames, each twice.
  const std::size_t before = 100, sensor_frames = before + 60 + 2 * in.frames;
  const test::RunResult run = run_tool(
      "puppet-run", {in.model, "--kinect", "--simulate", in.depth, "--simulate-unplug",
                     std::to_string(before), "--tracker", in.tracker, "--osc", receiver.target()});
  const std::vector<test::OscReceiver::Datagram> got = test::split_stream(receiver.stop()).frames;
  INFO(run.out << run.err);
  REQUIRE(run.exit_code == 0);
  CHECK_THAT(run.err, Catch::Contains("Kinect unplugged; waiting for it to come back"));
  CHECK_THAT(run.out,
             Catch::Contains(std::to_string(sensor_frames) + " depth frames at 30 fps -> " +
                             std::to_string(got.size()) + " frames"));
  CHECK_THAT(run.out, Catch::Contains(", 0 frames dropped\n"));
  CHECK_THAT(run.out, Catch::Contains("0 packets lost, 1 reconnects"));

  // Resumed within 2 s of the replug (the first frame after it, on the host clock).
  const std::string resumed = "the stream resumed ";
  const std::size_t at = run.out.find(resumed);
  REQUIRE(at != std::string::npos);
  const double resume_s = std::stod(run.out.substr(at + resumed.size()));
  INFO("resumed " << resume_s << " s after the replug");
  CHECK(resume_s < 2.0);

  // One bundle per output frame, in order: the sensor's frames and, while it was away, frames
  // of nobody (output frames before + 0 .. before + quiet - 1).
  REQUIRE(got.size() > sensor_frames);
  const std::size_t quiet = got.size() - sensor_frames;
  CHECK_THAT(run.out, Catch::Contains(std::to_string(quiet) + " frames of nobody sent"));
  std::vector<SentFrame> frames;
  for (const auto& d : got) frames.push_back(sent_frame(d.bytes));
  for (std::size_t f = 0; f < frames.size(); ++f) {
    INFO("frame " << f);
    REQUIRE(frames[f].number == static_cast<std::int32_t>(f));
    REQUIRE(frames[f].joints.size() == 5);
    if (f > 0) CHECK(frames[f].time_s > frames[f - 1].time_s);
  }

  // Driven before the unplug; eased out while the sensor was away (never rising, down to the
  // base pose); driven again once the person is back after the replug.
  CHECK(frames[before - 1].drive == Approx(1.0));
  for (std::size_t f = before; f < before + quiet; ++f) {
    INFO("quiet frame " << f);
    CHECK(frames[f].drive <= frames[f - 1].drive);
  }
  CHECK(frames[before + quiet - 1].drive == 0.0);
  double drive_after = 0;
  for (std::size_t f = before + quiet; f < frames.size(); ++f)
    drive_after = std::max(drive_after, frames[f].drive);
  CHECK(drive_after == Approx(1.0));

  // Never faster than the blend limit (0.2 rad a frame at 30 fps: tiny_model.cpp), across the
  // unplug and the replug: a gap of n frame periods allows n steps.
  double worst = 0;
  for (std::size_t f = 1; f < frames.size(); ++f) {
    const double periods =
        std::max(1.0, std::round((frames[f].time_s - frames[f - 1].time_s) * 30.0));
    for (std::size_t j = 0; j < 5; ++j) {
      const double per_period =
          turn_between(frames[f].joints[j], frames[f - 1].joints[j]) / periods;
      worst = std::max(worst, per_period);
      INFO("frame " << f << " joint " << j);
      CHECK(per_period <= 0.2 + 1e-3);
    }
  }
  INFO("fastest turn " << worst << " rad a frame");
  CHECK(worst > 0.01);  // the character did move
}
