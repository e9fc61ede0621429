// resample_frames: linear interpolation over time, the worse tracking state, gaps left
// alone, segments mapped.
#include <catch2/catch.hpp>

#include "model/joint_sets.h"
#include "skeleton/resample_frames.h"

using namespace puppet;
using formats::TrackingState;

namespace {

formats::UserFrame frame(double t, double x, TrackingState state = TrackingState::Tracked) {
  formats::UserFrame f;
  f.time_s = t;
  f.position_mm = {{x, 2 * x, 3 * x}, {-x, 0, 1000}};
  f.state = {state, TrackingState::Tracked};
  return f;
}

}  // namespace

TEST_CASE("resample: 15 fps to 30 fps interpolates halfway") {
  const std::vector<formats::UserFrame> in = {frame(0, 0), frame(1 / 15.0, 30),
                                              frame(2 / 15.0, 90)};
  const auto out = trainer::resample_frames(in);
  REQUIRE(out.size() == 5);
  CHECK(out[1].time_s == Approx(1 / 30.0));
  CHECK(out[1].position_mm[0].x == Approx(15));
  CHECK(out[1].position_mm[0].y == Approx(30));
  CHECK(out[2].position_mm[0].x == Approx(30));
  CHECK(out[3].position_mm[0].x == Approx(60));
  CHECK(out[4].position_mm[1].x == Approx(-90));
}

TEST_CASE("resample: irregular input keeps its clock") {
  // UTKinect-like: frame numbers of a 30 fps stream, rows only every few frames.
  const std::vector<formats::UserFrame> in = {frame(10 / 30.0, 0), frame(13 / 30.0, 30),
                                              frame(14 / 30.0, 40)};
  const auto out = trainer::resample_frames(in);
  REQUIRE(out.size() == 5);
  CHECK(out[0].time_s == Approx(10 / 30.0));
  CHECK(out[2].position_mm[0].x == Approx(20));
  CHECK(out[4].position_mm[0].x == Approx(40));
}

TEST_CASE("resample: the worse state, and no blend toward a lost joint") {
  const std::vector<formats::UserFrame> in = {frame(0, 100, TrackingState::Inferred),
                                              frame(0.1, 200),
                                              frame(0.2, 0, TrackingState::NotTracked)};
  const auto out = trainer::resample_frames(in);
  REQUIRE(out.size() == 7);
  CHECK(out[1].state[0] == TrackingState::Inferred);
  CHECK(out[1].position_mm[0].x == Approx(100 + 100 / 3.0));
  CHECK(out[4].state[0] == TrackingState::NotTracked);
  CHECK(out[4].position_mm[0].x == Approx(200));  // the tracked neighbour's, not a blend to 0
  CHECK(out[4].state[1] == TrackingState::Tracked);
}

TEST_CASE("resample: a gap longer than max_gap_s is not interpolated") {
  const std::vector<formats::UserFrame> in = {frame(0, 0), frame(1.0, 300)};
  const auto out = trainer::resample_frames(in);
  REQUIRE(out.size() == 31);
  CHECK(out[10].state[0] == TrackingState::NotTracked);
  CHECK(out[10].state[1] == TrackingState::NotTracked);
  CHECK(out[10].position_mm[0].x == 0);    // nearer to the first frame
  CHECK(out[20].position_mm[0].x == 300);  // nearer to the last
  CHECK(out[30].state[0] == TrackingState::Tracked);
}

TEST_CASE("resample: segments cover the frames of their time span") {
  formats::Recording r;
  r.joints = formats::kinect_v1();
  for (int i = 0; i < 10; ++i) {
    formats::UserFrame f;
    f.time_s = i / 15.0;
    f.position_mm.assign(formats::kv1::Count, {1, 2, 3});
    f.state.assign(formats::kv1::Count, TrackingState::Tracked);
    r.frames.push_back(f);
  }
  r.segments = {{"a", 2, 5}, {"b", 7, 7}};
  const formats::Recording out = trainer::resample_recording(r);
  REQUIRE(out.frames.size() == 19);
  REQUIRE(out.segments.size() == 2);
  CHECK(out.segments[0].first_frame == 4);
  CHECK(out.segments[0].last_frame == 10);
  CHECK(out.segments[1].first_frame == 14);  // a one-frame segment keeps its frame
  CHECK(out.segments[1].last_frame == 14);
  CHECK(out.metadata.at("resampled_fps") == std::to_string(30.0));
  CHECK_THROWS_AS(trainer::resample_frames(r.frames, {0, 0.5}), std::invalid_argument);
}
