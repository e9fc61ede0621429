#include "creature.h"

#include <cmath>
#include <string>

namespace puppet::sample {

using formats::axis_angle;
using formats::kPi;
using formats::Motion;
using formats::Quat;
using formats::Skeleton;
using formats::Vec3;

namespace {

const Vec3 kX{1, 0, 0}, kY{0, 1, 0}, kZ{0, 0, 1};

double deg(double d) {
  return d * kPi / 180.0;
}

void add(Skeleton& s, const std::string& name, const std::string& parent, Vec3 offset) {
  formats::Joint j;
  j.name = name;
  j.parent = parent.empty() ? -1 : s.find(parent);
  j.offset = offset;
  s.joints.push_back(j);
}

// Rotates joint `name` of frame f by q on top of its rest rotation.
void turn(Motion& m, const Skeleton& s, std::size_t f, const char* name, const Quat& q) {
  int j = s.find(name);
  m.rotation(f, static_cast<std::size_t>(j)) = q * m.rotation(f, static_cast<std::size_t>(j));
}

// Ears hang down the back at lift 0 and stand upright at lift 1.
void set_ears(Motion& m, const Skeleton& s, std::size_t f, double lift, double sway) {
  const double droop = deg(-110) * (1 - lift);  // about X: negative tips the ear backwards
  for (const char* side : {".L", ".R"}) {
    const double splay = (side[1] == 'L' ? 1 : -1) * deg(12 + 6 * sway);
    turn(m, s, f, (std::string("Ear1") + side).c_str(),
         axis_angle(kZ, -splay) * axis_angle(kX, droop * 0.6));
    turn(m, s, f, (std::string("Ear2") + side).c_str(), axis_angle(kX, droop * 0.3));
    turn(m, s, f, (std::string("Ear3") + side).c_str(), axis_angle(kX, droop * 0.1 + sway * 0.05));
  }
}

}  // namespace

Skeleton lop_skeleton() {
  Skeleton s;
  s.name = "Lop";
  add(s, "Hips", "", {0, 330, -120});
  add(s, "Spine", "Hips", {0, 10, 110});
  add(s, "Chest", "Spine", {0, 5, 120});
  add(s, "Neck", "Chest", {0, 70, 50});
  add(s, "Head", "Neck", {0, 60, 40});
  add(s, "Snout", "Head", {0, -10, 80});
  for (int side : {1, -1}) {
    const std::string sfx = side > 0 ? ".L" : ".R";
    const double x = side;
    add(s, "Ear1" + sfx, "Head", {28 * x, 35, -15});
    add(s, "Ear2" + sfx, "Ear1" + sfx, {0, 85, 0});
    add(s, "Ear3" + sfx, "Ear2" + sfx, {0, 80, 0});
    add(s, "EarTip" + sfx, "Ear3" + sfx, {0, 60, 0});
    add(s, "FrontUpper" + sfx, "Chest", {55 * x, -40, 20});
    add(s, "FrontLower" + sfx, "FrontUpper" + sfx, {0, -140, 0});
    add(s, "FrontPaw" + sfx, "FrontLower" + sfx, {0, -145, 10});
    add(s, "HindUpper" + sfx, "Hips", {60 * x, -25, -10});
    add(s, "HindLower" + sfx, "HindUpper" + sfx, {0, -145, 15});
    add(s, "HindPaw" + sfx, "HindLower" + sfx, {0, -150, -15});
  }
  add(s, "Tail1", "Hips", {0, 15, -60});
  add(s, "Tail2", "Tail1", {0, 20, -55});
  add(s, "Tail3", "Tail2", {0, 15, -45});
  s.body.up = kY;
  s.body.forward = kZ;
  s.body.forward_known = true;
  return s;
}

Motion lop_idle(const Skeleton& s, double fps) {
  const std::size_t frames = static_cast<std::size_t>(std::lround(2.0 * fps));
  Motion m = Motion::rest_pose(s, frames, fps);
  m.name = "Idle";
  for (std::size_t f = 0; f < frames; ++f) {
    const double t = 2 * kPi * static_cast<double>(f) / static_cast<double>(frames);
    turn(m, s, f, "Chest", axis_angle(kX, deg(2) * std::sin(t)));
    turn(m, s, f, "Head", axis_angle(kY, deg(6) * std::sin(t)));
    set_ears(m, s, f, 0.85 + 0.1 * std::sin(t), std::sin(2 * t));
    turn(m, s, f, "Tail1", axis_angle(kY, deg(15) * std::sin(t)));
    turn(m, s, f, "Tail2", axis_angle(kY, deg(10) * std::sin(t - 0.7)));
  }
  return m;
}

Motion lop_walk(const Skeleton& s, double fps) {
  const std::size_t frames = static_cast<std::size_t>(std::lround(1.0 * fps));
  Motion m = Motion::rest_pose(s, frames, fps);
  m.name = "Walk";
  const int hips = s.find("Hips");
  for (std::size_t f = 0; f < frames; ++f) {
    const double t = 2 * kPi * static_cast<double>(f) / static_cast<double>(frames);
    // Four-beat walk: hind left, front left, hind right, front right, a quarter apart; the
    // diagonal pairs (front left / hind right) are half a cycle apart from each other.
    struct Leg {
      const char* upper;
      const char* lower;
      double phase;
    };
    const Leg legs[] = {{"HindUpper.L", "HindLower.L", 0.0},
                        {"FrontUpper.L", "FrontLower.L", 0.5 * kPi},
                        {"HindUpper.R", "HindLower.R", kPi},
                        {"FrontUpper.R", "FrontLower.R", 1.5 * kPi}};
    for (const Leg& leg : legs) {
      const double swing = std::sin(t + leg.phase);
      const double lift = std::max(0.0, std::cos(t + leg.phase));  // knee folds on the way forward
      turn(m, s, f, leg.upper, axis_angle(kX, deg(-28) * swing));
      turn(m, s, f, leg.lower, axis_angle(kX, deg(35) * lift));
    }
    turn(m, s, f, "Spine", axis_angle(kY, deg(4) * std::sin(t)));
    turn(m, s, f, "Neck", axis_angle(kX, deg(5) * std::sin(2 * t)));
    set_ears(m, s, f, 0.7 + 0.15 * std::sin(2 * t + 1), std::sin(2 * t));
    turn(m, s, f, "Tail1", axis_angle(kY, deg(20) * std::sin(t)));
    turn(m, s, f, "Tail2", axis_angle(kY, deg(15) * std::sin(t - 0.8)));
    m.translation(f, static_cast<std::size_t>(hips)).y += 12 * std::sin(2 * t);
  }
  return m;
}

Motion lop_ears_raise(const Skeleton& s, const std::vector<double>& ear_lift, double fps) {
  Motion m = Motion::rest_pose(s, ear_lift.size(), fps);
  m.name = "EarsRaise";
  for (std::size_t f = 0; f < ear_lift.size(); ++f) {
    set_ears(m, s, f, ear_lift[f], 0);
    turn(m, s, f, "Head", axis_angle(kX, deg(-12) * ear_lift[f]));  // looks up with the ears
  }
  return m;
}

Motion lop_head_tilt(const Skeleton& s, const std::vector<double>& tilt, double fps) {
  Motion m = Motion::rest_pose(s, tilt.size(), fps);
  m.name = "HeadTilt";
  for (std::size_t f = 0; f < tilt.size(); ++f) {
    set_ears(m, s, f, 0, 0);  // the performer's hands hang: the ears as EarsRaise has them then
    turn(m, s, f, "Neck", axis_angle(kZ, deg(-20) * tilt[f]));
    turn(m, s, f, "Head", axis_angle(kZ, deg(-15) * tilt[f]));
  }
  return m;
}

}  // namespace puppet::sample
