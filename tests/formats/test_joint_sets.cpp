#include <catch2/catch.hpp>

#include "model/joint_sets.h"

using namespace puppet::formats;

TEST_CASE("Kinect v1 joint set: SDK order, tree, mirror pairs") {
  const JointSet& s = kinect_v1();
  REQUIRE(s.size() == 20);
  CHECK(s.names[kv1::HipCenter] == "HipCenter");
  CHECK(s.names[kv1::HandRight] == "HandRight");
  CHECK(s.names[kv1::FootRight] == "FootRight");
  CHECK(s.parents[kv1::HipCenter] == -1);
  CHECK(s.parents[kv1::ShoulderLeft] == kv1::ShoulderCenter);
  CHECK(s.parents[kv1::HipRight] == kv1::HipCenter);
  CHECK(s.mirror[kv1::HandLeft] == kv1::HandRight);
  CHECK(s.mirror[kv1::KneeRight] == kv1::KneeLeft);
  CHECK(s.mirror[kv1::Head] == kv1::Head);
  for (std::size_t j = 0; j < s.size(); ++j) CHECK(s.mirror[s.mirror[j]] == int(j));
}

TEST_CASE("Kinect v2 joint set: SDK order and a tree rooted at SpineBase") {
  const JointSet& s = kinect_v2();
  REQUIRE(s.size() == 25);
  CHECK(s.names[kv2::SpineShoulder] == "SpineShoulder");
  CHECK(s.names[kv2::ThumbRight] == "ThumbRight");
  CHECK(s.parents[kv2::Neck] == kv2::SpineShoulder);
  CHECK(s.mirror[kv2::HandTipLeft] == kv2::HandTipRight);
  // Every joint reaches the root without a cycle.
  for (std::size_t j = 0; j < s.size(); ++j) {
    int k = int(j), steps = 0;
    while (s.parents[k] >= 0 && steps++ < 30) k = s.parents[k];
    CHECK(k == kv2::SpineBase);
  }
  CHECK(builtin_joint_set("kinect-v2") == &s);
  CHECK(builtin_joint_set("kinect-v3") == nullptr);
}
