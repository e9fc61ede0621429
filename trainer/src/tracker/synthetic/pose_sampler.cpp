#include "tracker/synthetic/pose_sampler.h"

#include <algorithm>
#include <cmath>

#include "model/joint_sets.h"
#include "tracker/synthetic/body_shape.h"
#include "tracker/synthetic/portable_trig.h"
#include "tracker/synthetic/vectors.h"

namespace puppet::trainer::tracker::synthetic {
namespace {

using formats::Vec3;
namespace kv1 = formats::kv1;

// The body's own axes in the facing frame (posing.h): their left, up, front.
const Vec3 kLeft{-1, 0, 0}, kUp{0, 1, 0}, kFront{0, 0, -1};

SinCos angle(double degrees) {
  return portable_sin_cos(degrees * (formats::kPi / 180.0));
}

Vec3 unit(const Vec3& v) {
  return unit_or(v, kUp);
}

struct Torso {
  double bend = 0, lean = 0, twist = 0;  // degrees
  // The upper body's axes: turned by the twist, bent forward, leaned to the right; the lower
  // spine takes half of each.
  Vec3 upper(const Vec3& v, double share = 1) const {
    Vec3 r = rotated(v, kUp, angle(twist * share));
    r = rotated(r, kLeft, angle(bend * share));
    return rotated(r, kFront, angle(lean * share));
  }
};

struct ArmAngles {
  double elevation = 0, plane = 0, elbow = 0, twist = 0, wrist = 0;  // degrees
};

ArmAngles sample_arm(bool free, RandomStream& r) {
  ArmAngles a;
  if (!free) {
    a.elevation = r.uniform(0, 30);
    a.plane = r.uniform(-30, 90);
    a.elbow = r.uniform(0, 60);
    a.twist = r.uniform(-30, 30);
  } else {
    // 0 hangs, 90 level, 180 straight up; the plane 0 is out to the side, 90 to the front,
    // beyond 90 across the body, below 0 behind it. Across and behind, the arm rises less.
    a.plane = r.uniform(-45, 135);
    const double top = a.plane > 100 ? 125 : (a.plane < 0 ? 90 : 180);
    a.elevation = r.uniform(0, top);
    a.elbow = r.uniform(0, 150);
    a.twist = r.uniform(-100, 100);
  }
  a.wrist = r.uniform(-45, 45);
  return a;
}

struct LegAngles {
  double flexion = 0, abduction = 0, knee = 0, rotation = 0, foot = 90, toe_out = 10;  // degrees
};

LegAngles standing_leg(RandomStream& r) {
  LegAngles l;
  l.flexion = r.uniform(-10, 20);
  l.abduction = r.uniform(-5, 15);
  l.knee = r.uniform(0, 20);
  return l;
}

void finish_leg(LegAngles& l, RandomStream& r) {
  l.rotation = r.uniform(-25, 25);
  l.foot = r.uniform(65, 110);
  l.toe_out = r.uniform(-10, 30);
}

// Both legs by one style: standing, a step, a kick (forward or to the side) or a crouch;
// the leg that steps or kicks is either.
void sample_legs(const PoseStyles& s, RandomStream& r, LegAngles& left, LegAngles& right) {
  left = standing_leg(r);
  right = standing_leg(r);
  const bool left_acts = r.chance(0.5);
  LegAngles& acting = left_acts ? left : right;
  LegAngles& other = left_acts ? right : left;
  const double u = r.unit();
  if (u < s.stepping) {
    acting.flexion = r.uniform(-25, 50);
    acting.knee = r.uniform(0, 80);
    other.flexion = r.uniform(-25, 20);
    other.knee = r.uniform(0, 30);
  } else if (u < s.stepping + s.kicking) {
    if (r.chance(0.5)) {
      acting.flexion = r.uniform(30, 110);
      acting.abduction = r.uniform(-10, 20);
      acting.knee = r.uniform(0, 100);
    } else {
      acting.abduction = r.uniform(25, 60);
      acting.flexion = r.uniform(-10, 40);
      acting.knee = r.uniform(0, 40);
    }
  } else if (u < s.stepping + s.kicking + s.crouching) {
    for (LegAngles* l : {&left, &right}) {
      l->flexion = r.uniform(30, 110);
      l->abduction = r.uniform(-5, 30);
      l->knee = r.uniform(40, 140);
    }
  }
  finish_leg(left, r);
  finish_leg(right, r);
}

Torso sample_torso(const PoseStyles& s, RandomStream& r) {
  Torso t;
  const double u = r.unit();
  if (u < s.bending) {
    t.bend = r.uniform(20, 95);
    t.lean = r.uniform(-10, 10);
    t.twist = r.uniform(-30, 30);
  } else if (u < s.bending + s.leaning) {
    t.bend = r.uniform(-10, 30);
    t.lean = r.uniform(-30, 30);
    t.twist = r.uniform(-25, 25);
  } else {
    t.bend = r.uniform(-5, 12);
    t.lean = r.uniform(-6, 6);
    t.twist = r.uniform(-15, 15);
  }
  return t;
}

struct ArmJoints {
  int shoulder, elbow, wrist, hand;
};

void place_arm(const Torso& torso, const ArmAngles& a, double side, const ArmJoints& ids,
               double droop, const std::array<double, 20>& bone, Joints& j) {
  const Vec3 out = kLeft * side;  // toward this arm's side
  const SinCos d = angle(droop);
  j[ids.shoulder] =
      j[kv1::ShoulderCenter] + torso.upper(unit(out * d.cos - kUp * d.sin)) * bone[ids.shoulder];
  const SinCos e = angle(a.elevation), p = angle(a.plane);
  const Vec3 upper_arm = torso.upper(kUp * -e.cos + (out * p.cos + kFront * p.sin) * e.sin);
  // The elbow bends toward the front of the arm, turned about it by the twist.
  const Vec3 bend = rotated(perpendicular(upper_arm, torso.upper(kFront), torso.upper(kUp)),
                            upper_arm, angle(a.twist * side));
  const SinCos k = angle(a.elbow);
  const Vec3 forearm = upper_arm * k.cos + bend * k.sin;
  const Vec3 hinge = unit(formats::cross(forearm, perpendicular(forearm, bend, out)));
  const Vec3 hand = rotated(forearm, hinge, angle(a.wrist));
  j[ids.elbow] = j[ids.shoulder] + upper_arm * bone[ids.elbow];
  j[ids.wrist] = j[ids.elbow] + forearm * bone[ids.wrist];
  j[ids.hand] = j[ids.wrist] + unit(hand) * bone[ids.hand];
}

struct LegJoints {
  int hip, knee, ankle, foot;
};

void place_leg(const LegAngles& l, double side, const LegJoints& ids,
               const std::array<double, 20>& bone, Joints& j) {
  const Vec3 out = kLeft * side;
  const SinCos f = angle(l.flexion), a = angle(l.abduction);
  const Vec3 thigh = unit(kUp * (-f.cos * a.cos) + kFront * (f.sin * a.cos) + out * a.sin);
  // The knee bends the shin backward, the thigh's own rotation turning that plane.
  const Vec3 back = rotated(perpendicular(thigh, -kFront, -kUp), thigh, angle(l.rotation * side));
  const SinCos k = angle(l.knee);
  const Vec3 shin = thigh * k.cos + back * k.sin;
  const Vec3 toes = rotated(perpendicular(shin, kFront, -back), shin, angle(l.toe_out * side));
  const SinCos ft = angle(l.foot);
  j[ids.knee] = j[ids.hip] + thigh * bone[ids.knee];
  j[ids.ankle] = j[ids.knee] + shin * bone[ids.ankle];
  j[ids.foot] = j[ids.ankle] + unit(shin * ft.cos + toes * ft.sin) * bone[ids.foot];
}

}  // namespace

Joints sample_pose(const PoseStyles& s, RandomStream& r) {
  const std::array<double, 20> bone = average_bones(1750);
  const Torso torso = sample_torso(s, r);
  ArmAngles left = sample_arm(r.chance(s.free_arm), r);
  ArmAngles right = sample_arm(r.chance(s.free_arm), r);
  if (r.chance(s.mirrored_arms)) {
    right = left;
    right.elevation = std::clamp(right.elevation + r.uniform(-8, 8), 0.0, 180.0);
    right.plane += r.uniform(-8, 8);
    right.elbow = std::clamp(right.elbow + r.uniform(-8, 8), 0.0, 150.0);
  }
  LegAngles left_leg, right_leg;
  sample_legs(s, r, left_leg, right_leg);
  const double hip_drop = r.uniform(0, 30), head_pitch = r.uniform(-20, 40);
  const double head_roll = r.uniform(-20, 20);
  // Shoulders droop below level; a raised arm lifts its shoulder.
  const double droop_left = r.uniform(5, 25) - (left.elevation > 100 ? 12 : 0);
  const double droop_right = r.uniform(5, 25) - (right.elevation > 100 ? 12 : 0);

  Joints j{};
  j[kv1::HipCenter] = {0, 0, 0};
  j[kv1::Spine] = torso.upper(kUp, 0.5) * bone[kv1::Spine];
  j[kv1::ShoulderCenter] = j[kv1::Spine] + torso.upper(kUp) * bone[kv1::ShoulderCenter];
  const Vec3 neck = rotated(rotated(kUp, kLeft, angle(head_pitch)), kFront, angle(head_roll));
  j[kv1::Head] = j[kv1::ShoulderCenter] + torso.upper(neck) * bone[kv1::Head];
  place_arm(torso, left, 1, {kv1::ShoulderLeft, kv1::ElbowLeft, kv1::WristLeft, kv1::HandLeft},
            droop_left, bone, j);
  place_arm(torso, right, -1,
            {kv1::ShoulderRight, kv1::ElbowRight, kv1::WristRight, kv1::HandRight}, droop_right,
            bone, j);
  const SinCos drop = angle(hip_drop);
  for (double side : {1.0, -1.0}) {
    const int hip = side > 0 ? kv1::HipLeft : kv1::HipRight;
    j[static_cast<std::size_t>(hip)] =
        unit(kLeft * (side * drop.cos) - kUp * drop.sin) * bone[static_cast<std::size_t>(hip)];
  }
  place_leg(left_leg, 1, {kv1::HipLeft, kv1::KneeLeft, kv1::AnkleLeft, kv1::FootLeft}, bone, j);
  place_leg(right_leg, -1, {kv1::HipRight, kv1::KneeRight, kv1::AnkleRight, kv1::FootRight}, bone,
            j);
  return j;
}

}  // namespace puppet::trainer::tracker::synthetic
