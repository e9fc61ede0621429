#include "tiny_project.h"

#include <cmath>

#include "inputs/inputs.h"
#include "model/joint_sets.h"
#include "skeleton/canonical_user.h"
#include "skeleton/forward_kinematics.h"

namespace puppet::test {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr std::size_t kFrames = 90;

formats::Skeleton critter() {
  formats::Skeleton s;
  s.name = "critter";
  auto add = [&](const char* name, int parent, formats::Vec3 offset) {
    formats::Joint j;
    j.name = name;
    j.parent = parent;
    j.offset = offset;
    s.joints.push_back(j);
    return static_cast<int>(s.joints.size()) - 1;
  };
  const int hips = add("Hips", -1, {0, 400, 0});
  const int chest = add("Chest", hips, {0, 0, 300});
  const int head = add("Head", chest, {0, 100, 150});
  add("EarL", head, {-40, 80, 0});
  add("EarR", head, {40, 80, 0});
  for (auto [name, parent, x, z] :
       {std::tuple{"FrontLegL", chest, -80.0, 0.0}, std::tuple{"FrontLegR", chest, 80.0, 0.0},
        std::tuple{"BackLegL", hips, -80.0, -50.0}, std::tuple{"BackLegR", hips, 80.0, -50.0}}) {
    const int upper = add(name, parent, {x, -50, z});
    add((std::string(name) + "Paw").c_str(), upper, {0, -300, 0});
  }
  add("Tail", hips, {0, 50, -200});
  return s;
}

// Both arms swing up about the body's left-right axis by `lift` radians.
formats::UserFrame user_frame(double time_s, double lift, double sway_mm) {
  static const formats::Skeleton user = trainer::canonical_user_skeleton(formats::kinect_v1());
  formats::Motion m = formats::Motion::rest_pose(user, 1, 30);
  for (const char* shoulder : {"ShoulderLeft", "ShoulderRight"}) {
    m.rotation(0, static_cast<std::size_t>(user.find(shoulder))) =
        formats::axis_angle({1, 0, 0}, -lift);
  }
  const trainer::Pose pose = trainer::forward_kinematics(user, m, 0);
  formats::UserFrame f;
  f.time_s = time_s;
  for (std::size_t j = 0; j < user.size(); ++j) {
    const Eigen::Vector3d& p = pose.position[j];
    f.position_mm.push_back({p.x() + sway_mm, p.y(), p.z() + 2500});
    f.state.push_back(formats::TrackingState::Tracked);
  }
  return f;
}

formats::Recording recording(bool raising, const std::string& subject) {
  formats::Recording r;
  r.joints = formats::kinect_v1();
  r.metadata["subject"] = subject;
  for (std::size_t i = 0; i < kFrames; ++i) {
    const double t = static_cast<double>(i) / 30;
    const double phase = std::sin(kPi * static_cast<double>(i) / (kFrames - 1));
    r.frames.push_back(
        user_frame(t, raising ? 2.6 * phase : 0.0, raising ? 0.0 : 15 * std::sin(t * 3)));
  }
  r.segments.push_back({raising ? "raise" : "stand", 0, kFrames - 1});
  return r;
}

}  // namespace

TinyProject make_tiny_project(const std::string& dir) {
  TinyProject p;
  p.dir = dir;
  p.character = dir + "/critter.bvh";
  p.raise = dir + "/raise.rec";
  p.stand = dir + "/stand.rec";
  const formats::Skeleton s = critter();
  formats::Motion ears = formats::Motion::rest_pose(s, kFrames, 30);
  ears.name = "EarsUp";
  for (std::size_t f = 0; f < kFrames; ++f) {
    const double phase = std::sin(kPi * static_cast<double>(f) / (kFrames - 1));
    for (const char* ear : {"EarL", "EarR"}) {
      ears.rotation(f, static_cast<std::size_t>(s.find(ear))) =
          formats::axis_angle({1, 0, 0}, 0.8 * phase);
    }
  }
  formats::save_character(p.character, s, {ears});
  formats::save_user_frames(p.raise, recording(true, "a"));
  formats::save_user_frames(p.stand, recording(false, "b"));
  p.toml =
      "format = \"puppet-project\"\n"                                     // 1
      "version = 1\n"                                                     // 2
      "[character]\n"                                                     // 3
      "file = \"critter.bvh\"\n"                                          // 4
      "[matching]\n"                                                      // 5
      "pins = [[\"ElbowLeft\", \"EarL\"], [\"ElbowRight\", \"EarR\"]]\n"  // 6
      "[[pair]]\n"                                                        // 7
      "user = \"raise.rec\"\n"                                            // 8
      "character = \"critter.bvh\"\n"                                     // 9
      "[[class]]\n"                                                       // 10
      "name = \"stand\"\n"                                                // 11
      "examples = [\"stand.rec\"]\n"                                      // 12
      "[[class]]\n"                                                       // 13
      "name = \"raise\"\n"                                                // 14
      "examples = [\"raise.rec\"]\n"                                      // 15
      "[classifier]\n"                                                    // 16
      "cross_validation = \"k-fold\"\n"                                   // 17
      "folds = 2\n";                                                      // 18
  return p;
}

}  // namespace puppet::test
