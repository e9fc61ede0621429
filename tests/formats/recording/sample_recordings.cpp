#include "sample_recordings.h"

#include <catch2/catch.hpp>

#include <cstring>
#include <random>

namespace puppet::test {

using formats::JointSet;
using formats::Recording;
using formats::TrackingState;

JointSet custom_joint_set() {
  JointSet set;
  set.name = "dragon rig, v2 %";
  // Parents need not come before children; names with spaces, commas, quotes and UTF-8.
  set.names = {"Tail 2", "Root", "Wing,Left", "Wing\"Right\"", "Tail 1", "Kopf\xC3\xBC"};
  set.parents = {4, -1, 1, 1, 1, 1};
  set.mirror = {0, 1, 3, 2, 4, 5};
  return set;
}

static bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

Recording sample_recording(const JointSet& joints, std::size_t frames, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coord(-3000.0, 3000.0);
  std::uniform_real_distribution<double> step(0.0, 0.05);
  Recording rec;
  rec.joints = joints;
  rec.metadata = {{"source", "kinect"},
                  {"subject", "Jane Doe, 2nd take"},
                  {"notes", "line1\nline2\t% \"quoted\" = , #"},
                  {"empty", ""}};
  double t = 1.0 / 3.0;
  for (std::size_t f = 0; f < frames; ++f) {
    formats::UserFrame frame;
    if (f > 0 && f % 7 != 0) t += step(rng);  // every 7th frame repeats the time
    frame.time_s = t;
    for (std::size_t j = 0; j < joints.size(); ++j) {
      formats::Vec3 p{coord(rng), coord(rng), coord(rng)};
      if ((f + j) % 11 == 0) p.x = -0.0;
      if ((f + j) % 13 == 0) p.y = 1e-300;  // tiny, still exact
      if ((f + j) % 17 == 0) p.z = 999999999.99999988;
      frame.position_mm.push_back(p);
      frame.state.push_back(static_cast<TrackingState>((f * 3 + j) % 3));
    }
    rec.frames.push_back(frame);
  }
  if (frames >= 4) {
    rec.segments.push_back({"wave", 1, frames - 2});
    rec.segments.push_back({"", 0, 0});  // empty label
    rec.segments.push_back({"jump up, land", frames / 2, frames - 1});
    rec.segments.push_back({"first", 0, 2});  // out of last-frame order
  }
  return rec;
}

std::vector<Recording> sample_recordings() {
  std::vector<Recording> all;
  all.push_back(sample_recording(formats::kinect_v1(), 40, 1));
  all.push_back(sample_recording(formats::kinect_v2(), 25, 2));
  all.push_back(sample_recording(custom_joint_set(), 30, 3));
  Recording empty;
  empty.joints = formats::kinect_v1();
  all.push_back(empty);
  return all;
}

void require_same(const Recording& a, const Recording& b) {
  REQUIRE(a.joints.name == b.joints.name);
  REQUIRE(a.joints.names == b.joints.names);
  REQUIRE(a.joints.parents == b.joints.parents);
  REQUIRE(a.joints.mirror == b.joints.mirror);
  REQUIRE(a.metadata == b.metadata);
  REQUIRE(a.segments.size() == b.segments.size());
  for (std::size_t i = 0; i < a.segments.size(); ++i) {
    CHECK(a.segments[i].label == b.segments[i].label);
    CHECK(a.segments[i].first_frame == b.segments[i].first_frame);
    CHECK(a.segments[i].last_frame == b.segments[i].last_frame);
  }
  REQUIRE(a.frames.size() == b.frames.size());
  for (std::size_t f = 0; f < a.frames.size(); ++f) {
    INFO("frame " << f);
    const auto& fa = a.frames[f];
    const auto& fb = b.frames[f];
    REQUIRE(same_bits(fa.time_s, fb.time_s));
    REQUIRE(fa.position_mm.size() == fb.position_mm.size());
    REQUIRE(fa.state == fb.state);
    for (std::size_t j = 0; j < fa.position_mm.size(); ++j) {
      INFO("joint " << j);
      REQUIRE(same_bits(fa.position_mm[j].x, fb.position_mm[j].x));
      REQUIRE(same_bits(fa.position_mm[j].y, fb.position_mm[j].y));
      REQUIRE(same_bits(fa.position_mm[j].z, fb.position_mm[j].z));
    }
  }
}

}  // namespace puppet::test
