// The pipeline with the skeleton slot filled by a stand-in tracker, a recording as the
// source, and a snapshot PNG: what plugs in later needs no driver change.
#include <catch2/catch.hpp>

#include "core/files.h"
#include "image/png.h"
#include "io/depth_image.h"
#include "io/depth_recording.h"
#include "io/frame_pipeline.h"
#include "io/recording_depth_source.h"
#include "model/joint_sets.h"
#include "test_paths.h"

using namespace puppet::drivers;

namespace {

// Reports one "user" per frame at the nearest valid pixel: enough to prove the slot works.
class NearestPointTracker : public io::SkeletonSource {
 public:
  const puppet::formats::JointSet& joints() const override { return puppet::formats::kinect_v1(); }
  std::vector<puppet::formats::UserFrame> track(const io::DepthFrame& frame,
                                                const kinect::DepthToMm& to_mm) override {
    ++calls;
    puppet::formats::UserFrame u;
    u.time_s = frame.host_time_s;
    std::uint16_t nearest = 0xFFFF;
    for (auto raw : frame.raw) {
      const auto mm = to_mm.mm[raw & 0x7FF];
      if (mm != 0 && mm < nearest) nearest = mm;
    }
    u.position_mm.assign(joints().size(), {0, 0, static_cast<double>(nearest)});
    u.state.assign(joints().size(), puppet::formats::TrackingState::Inferred);
    return {u};
  }
  int calls = 0;
};

}  // namespace

TEST_CASE("recording -> pipeline -> tracker slot and sinks") {
  const std::string dir = puppet::test::scratch_dir("driver_pipeline");
  io::DepthRecordingInfo info;
  info.width = 4;
  info.height = 2;
  info.to_mm = kinect::depth_table_fallback();
  {
    io::DepthRecordingWriter w(dir + "/r.pdepth", info);
    for (int i = 0; i < 5; ++i) {
      io::DepthFrame f;
      f.width = 4;
      f.height = 2;
      f.number = static_cast<std::uint64_t>(i);
      f.dropped_before = i == 3 ? 2 : 0;
      f.raw = {2047, 600, 700, 800, 900, 1000, 2047, static_cast<std::uint16_t>(500 + i)};
      w.write(f);
    }
    w.close();
  }
  io::RecordingDepthSource source(dir + "/r.pdepth");
  io::FramePipeline pipeline(source);
  NearestPointTracker tracker;
  pipeline.set_skeleton_source(&tracker);
  int depth_seen = 0;
  std::vector<double> nearest;
  pipeline.add_depth_sink([&](const io::DepthFrame&) { ++depth_seen; });
  pipeline.add_user_sink(
      [&](const puppet::formats::UserFrame& u) { nearest.push_back(u.position_mm[0].z); });
  std::atomic<bool> stop{false};
  const auto result = pipeline.run(0, stop);
  CHECK(result.frames == 5);
  CHECK(result.frames_dropped == 2);
  CHECK(result.user_frames == 5);
  CHECK(result.ended);
  CHECK(depth_seen == 5);
  CHECK(tracker.calls == 5);
  REQUIRE(nearest.size() == 5);
  CHECK(nearest[0] == info.to_mm.mm[500]);
}

TEST_CASE("a depth snapshot is a colour PNG of the frame's size") {
  const std::string dir = puppet::test::scratch_dir("driver_snapshot");
  io::DepthFrame f;
  f.width = 64;
  f.height = 48;
  for (int i = 0; i < 64 * 48; ++i)
    f.raw.push_back(static_cast<std::uint16_t>(i % 64 < 8 ? 2047 : 500 + (i % 64) * 8));
  io::write_depth_png(f, kinect::depth_table_fallback(), dir + "/d.png");
  const puppet::formats::RgbImage image = puppet::formats::read_png(dir + "/d.png");
  CHECK(image.width == 64);
  CHECK(image.height == 48);
  const std::uint8_t* none = image.pixel(0, 0);
  CHECK((none[0] | none[1] | none[2]) == 0);  // no reading: black
  const std::uint8_t* depth = image.pixel(40, 0);
  CHECK((depth[0] | depth[1] | depth[2]) != 0);  // a depth: coloured
  CHECK(std::array<std::uint8_t, 3>{depth[0], depth[1], depth[2]} ==
        io::depth_colour(kinect::depth_table_fallback().mm[500 + 40 * 8]));
  CHECK(io::depth_colour(0) == std::array<std::uint8_t, 3>{0, 0, 0});
  CHECK(io::depth_colour(500) != io::depth_colour(4000));
}
