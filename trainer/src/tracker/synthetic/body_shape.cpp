#include "tracker/synthetic/body_shape.h"

#include <algorithm>

#include "model/joint_sets.h"

namespace puppet::trainer::tracker::synthetic {
namespace {

namespace kv1 = formats::kv1;

// Bone length / standing height of an adult, from the median bone lengths of the MSR Action3D
// reference skeletons (subjects s01-s04, s07, s08), each subject's height taken as the span
// from the lowest foot joint to the head joint plus 130 mm (docs/tracker/synthetic.md).
constexpr double kSpine = 0.122, kNeck = 0.160, kHead = 0.134, kClavicle = 0.128;
constexpr double kUpperArm = 0.157, kForearm = 0.165, kHand = 0.042;
constexpr double kHip = 0.120, kThigh = 0.315, kShin = 0.245, kFoot = 0.100;

// 0 for an adult (1.75 m and up), 1 for a small child (1 m), linear between.
double childlike(double height_mm) {
  return std::clamp((1750.0 - height_mm) / 750.0, 0.0, 1.0);
}

void set_pair(std::array<double, 20>& b, int left, int right, double mm) {
  b[static_cast<std::size_t>(left)] = mm;
  b[static_cast<std::size_t>(right)] = mm;
}

}  // namespace

std::array<double, 20> average_bones(double h) {
  // A small child's head is about a fifth of their height (an adult's an eighth), their legs
  // a little shorter in proportion.
  const double c = childlike(h);
  const double head = 1 + 0.35 * c, legs = 1 - 0.08 * c, torso = 1 + 0.03 * c;
  std::array<double, 20> b{};
  b[kv1::Spine] = kSpine * h * torso;
  b[kv1::ShoulderCenter] = kNeck * h * torso;
  b[kv1::Head] = kHead * h * head;
  set_pair(b, kv1::ShoulderLeft, kv1::ShoulderRight, kClavicle * h);
  set_pair(b, kv1::ElbowLeft, kv1::ElbowRight, kUpperArm * h);
  set_pair(b, kv1::WristLeft, kv1::WristRight, kForearm * h);
  set_pair(b, kv1::HandLeft, kv1::HandRight, kHand * h);
  set_pair(b, kv1::HipLeft, kv1::HipRight, kHip * h);
  set_pair(b, kv1::KneeLeft, kv1::KneeRight, kThigh * h * legs);
  set_pair(b, kv1::AnkleLeft, kv1::AnkleRight, kShin * h * legs);
  set_pair(b, kv1::FootLeft, kv1::FootRight, kFoot * h * legs);
  return b;
}

BodyShape average_body(double h) {
  BodyShape b;  // the member defaults are an average adult of 1.75 m
  const double s = h / BodyShape{}.height_mm;
  // Heads grow less than the rest of the body: a 1 m child's head is about 85 % of an
  // adult's breadth.
  const double head = 1 - 0.15 * childlike(h);
  b.height_mm = h;
  b.bone_mm = average_bones(h);
  for (double* v : {&b.head_half_width, &b.head_half_depth, &b.head_half_height, &b.head_drop_mm}) {
    *v *= head;
  }
  for (double* v :
       {&b.neck_radius,      &b.chest_half_width,  &b.chest_half_depth,  &b.waist_half_width,
        &b.waist_half_depth, &b.pelvis_half_width, &b.pelvis_half_depth, &b.shoulder_radius,
        &b.elbow_radius,     &b.wrist_radius,      &b.hand_half_width,   &b.hand_half_thickness,
        &b.hand_extra_mm,    &b.thigh_radius,      &b.knee_radius,       &b.ankle_radius,
        &b.thigh_inset_mm,   &b.foot_half_width,   &b.foot_half_height,  &b.foot_extra_mm}) {
    *v *= s;
  }
  return b;
}

BodyShape sample_body(const BodyRanges& r, RandomStream& random) {
  BodyShape b = average_body(r.height_mm.sample(random));
  // Lengths, group by group; left and right stay equal.
  const double torso = r.torso_length.sample(random), arms = r.arm_length.sample(random);
  const double legs = r.leg_length.sample(random), shoulders = r.shoulder_width.sample(random);
  const double hips = r.hip_width.sample(random), head_length = r.head_length.sample(random);
  auto& bone = b.bone_mm;
  bone[kv1::Spine] *= torso;
  bone[kv1::ShoulderCenter] *= torso;
  bone[kv1::Head] *= head_length;
  for (int j : {kv1::ShoulderLeft, kv1::ShoulderRight})
    bone[static_cast<std::size_t>(j)] *= shoulders;
  for (int j : {kv1::ElbowLeft, kv1::ElbowRight, kv1::WristLeft, kv1::WristRight, kv1::HandLeft,
                kv1::HandRight}) {
    bone[static_cast<std::size_t>(j)] *= arms;
  }
  for (int j : {kv1::HipLeft, kv1::HipRight}) bone[static_cast<std::size_t>(j)] *= hips;
  const double feet = r.foot_length.sample(random);
  for (int j : {kv1::FootLeft, kv1::FootRight}) bone[static_cast<std::size_t>(j)] *= feet;
  for (int j : {kv1::KneeLeft, kv1::KneeRight, kv1::AnkleLeft, kv1::AnkleRight, kv1::FootLeft,
                kv1::FootRight}) {
    bone[static_cast<std::size_t>(j)] *= legs;
  }

  // Girths: the build on all, then the torso's and the limbs' own factors.
  const double build = r.build.sample(random);
  const double torso_girth = build * r.torso_girth.sample(random);
  const double limb_girth = build * r.limb_girth.sample(random);
  const double depth = r.torso_depth.sample(random);
  const double head = r.head_size.sample(random);
  for (double* v : {&b.chest_half_width, &b.waist_half_width, &b.pelvis_half_width}) {
    *v *= torso_girth;
  }
  for (double* v : {&b.chest_half_depth, &b.waist_half_depth, &b.pelvis_half_depth}) {
    *v *= torso_girth * depth;
  }
  for (double* v : {&b.neck_radius, &b.shoulder_radius, &b.elbow_radius, &b.wrist_radius,
                    &b.thigh_radius, &b.knee_radius, &b.ankle_radius}) {
    *v *= limb_girth;
  }
  for (double* v : {&b.head_half_width, &b.head_half_depth, &b.head_half_height}) *v *= head;
  // Where the head and the thighs sit against their joints: the real subjects differ.
  const BodyShape adult;
  b.head_drop_mm = r.head_drop_mm.sample(random) * (b.head_half_width / adult.head_half_width);
  b.thigh_inset_mm = r.thigh_inset_mm.sample(random) * (b.height_mm / adult.height_mm);
  b.clothing_mm = r.clothing_mm.sample(random);
  if (random.chance(r.skirt_probability)) {
    b.skirt_length = r.skirt_length.sample(random);
    b.skirt_flare_mm = r.skirt_flare_mm.sample(random);
  }
  return b;
}

}  // namespace puppet::trainer::tracker::synthetic
