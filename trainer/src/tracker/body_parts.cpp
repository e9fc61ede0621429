#include "tracker/body_parts.h"

#include <cmath>
#include <limits>

#include "model/joint_sets.h"

namespace puppet::trainer::tracker {
namespace {

using formats::Vec3;
namespace kv1 = formats::kv1;

struct Bone {
  int from, to;
  BodyPart part;       // the part, or the left half for a split spine bone
  bool split = false;  // a spine bone: the right half is part + 1
};

constexpr Bone kBones[] = {
    {kv1::ShoulderCenter, kv1::Head, kHead},
    {kv1::Spine, kv1::ShoulderCenter, kTorsoUpperLeft, true},
    {kv1::HipCenter, kv1::Spine, kTorsoLowerLeft, true},
    {kv1::ShoulderCenter, kv1::ShoulderLeft, kShoulderLeft},
    {kv1::ShoulderLeft, kv1::ElbowLeft, kUpperArmLeft},
    {kv1::ElbowLeft, kv1::WristLeft, kForearmLeft},
    {kv1::WristLeft, kv1::HandLeft, kHandLeft},
    {kv1::ShoulderCenter, kv1::ShoulderRight, kShoulderRight},
    {kv1::ShoulderRight, kv1::ElbowRight, kUpperArmRight},
    {kv1::ElbowRight, kv1::WristRight, kForearmRight},
    {kv1::WristRight, kv1::HandRight, kHandRight},
    {kv1::HipCenter, kv1::HipLeft, kHipLeft},
    {kv1::HipLeft, kv1::KneeLeft, kThighLeft},
    {kv1::KneeLeft, kv1::AnkleLeft, kShinLeft},
    {kv1::AnkleLeft, kv1::FootLeft, kFootLeft},
    {kv1::HipCenter, kv1::HipRight, kHipRight},
    {kv1::HipRight, kv1::KneeRight, kThighRight},
    {kv1::KneeRight, kv1::AnkleRight, kShinRight},
    {kv1::AnkleRight, kv1::FootRight, kFootRight},
};

constexpr const char* kNames[kPartCount] = {"head",
                                            "left upper torso",
                                            "right upper torso",
                                            "left lower torso",
                                            "right lower torso",
                                            "left shoulder",
                                            "left upper arm",
                                            "left forearm",
                                            "left hand",
                                            "right shoulder",
                                            "right upper arm",
                                            "right forearm",
                                            "right hand",
                                            "left hip",
                                            "left thigh",
                                            "left shin",
                                            "left foot",
                                            "right hip",
                                            "right thigh",
                                            "right shin",
                                            "right foot"};

double squared_distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a, ap = p - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0 ? std::fmin(1.0, std::fmax(0.0, dot(ap, ab) / len2)) : 0.0;
  const Vec3 d = ap - ab * t;
  return dot(d, d);
}

// The person's left-to-right direction (toward their right side): the shoulders' line, or
// the hips' when the shoulders coincide.
Vec3 left_to_right(const Joints& j) {
  Vec3 d = j[kv1::ShoulderRight] - j[kv1::ShoulderLeft];
  if (dot(d, d) < 1e-6) d = j[kv1::HipRight] - j[kv1::HipLeft];
  return d;
}

}  // namespace

std::string_view part_name(int part) {
  return part >= 0 && part < kPartCount ? kNames[part] : "none";
}

int mirrored_part(int part) {
  switch (part) {
    case kHead:
      return kHead;
    case kTorsoUpperLeft:
      return kTorsoUpperRight;
    case kTorsoUpperRight:
      return kTorsoUpperLeft;
    case kTorsoLowerLeft:
      return kTorsoLowerRight;
    case kTorsoLowerRight:
      return kTorsoLowerLeft;
    default:
      break;
  }
  if (part >= kShoulderLeft && part <= kHandLeft) return part + 4;
  if (part >= kShoulderRight && part <= kHandRight) return part - 4;
  if (part >= kHipLeft && part <= kFootLeft) return part + 4;
  if (part >= kHipRight && part <= kFootRight) return part - 4;
  return part;
}

std::array<std::uint8_t, 3> part_colour(int part) {
  // Hand-picked: each left part a warm tone, its right counterpart the matching cool one.
  static constexpr std::uint8_t kColours[kPartCount][3] = {
      {200, 200, 200},                                                // head
      {240, 170, 60},  {60, 170, 240},                                // upper torso L, R
      {200, 120, 40},  {40, 120, 200},                                // lower torso L, R
      {250, 210, 80},  {230, 110, 60}, {240, 60, 60}, {255, 0, 120},  // left arm
      {80, 210, 250},  {60, 110, 230}, {60, 60, 240}, {0, 200, 160},  // right arm
      {180, 150, 40},  {220, 80, 20},  {160, 40, 40}, {120, 0, 60},   // left leg
      {40, 150, 180},  {20, 80, 220},  {40, 40, 160}, {0, 90, 110}};  // right leg
  if (part < 0 || part >= kPartCount) return {0, 0, 0};
  return {kColours[part][0], kColours[part][1], kColours[part][2]};
}

std::uint32_t parts_voting_for(int joint) {
  const auto bits = [](std::initializer_list<int> parts) {
    std::uint32_t m = 0;
    for (int p : parts) m |= 1u << p;
    return m;
  };
  switch (joint) {
    case kv1::HipCenter:
      return bits({kTorsoLowerLeft, kTorsoLowerRight, kHipLeft, kHipRight});
    case kv1::Spine:
      return bits({kTorsoLowerLeft, kTorsoLowerRight, kTorsoUpperLeft, kTorsoUpperRight});
    case kv1::ShoulderCenter:
      return bits({kHead, kTorsoUpperLeft, kTorsoUpperRight, kShoulderLeft, kShoulderRight});
    case kv1::Head:
      return bits({kHead});
    case kv1::ShoulderLeft:
      return bits({kShoulderLeft, kUpperArmLeft, kTorsoUpperLeft});
    case kv1::ElbowLeft:
      return bits({kUpperArmLeft, kForearmLeft});
    case kv1::WristLeft:
    case kv1::HandLeft:
      return bits({kForearmLeft, kHandLeft});
    case kv1::ShoulderRight:
      return bits({kShoulderRight, kUpperArmRight, kTorsoUpperRight});
    case kv1::ElbowRight:
      return bits({kUpperArmRight, kForearmRight});
    case kv1::WristRight:
    case kv1::HandRight:
      return bits({kForearmRight, kHandRight});
    case kv1::HipLeft:
      return bits({kHipLeft, kThighLeft, kTorsoLowerLeft});
    case kv1::KneeLeft:
      return bits({kThighLeft, kShinLeft});
    case kv1::AnkleLeft:
    case kv1::FootLeft:
      return bits({kShinLeft, kFootLeft});
    case kv1::HipRight:
      return bits({kHipRight, kThighRight, kTorsoLowerRight});
    case kv1::KneeRight:
      return bits({kThighRight, kShinRight});
    case kv1::AnkleRight:
    case kv1::FootRight:
      return bits({kShinRight, kFootRight});
    default:
      return 0;
  }
}

BodyPart label_point(const Vec3& point, const Joints& joints) {
  double best = std::numeric_limits<double>::infinity();
  const Bone* nearest = &kBones[0];
  for (const Bone& bone : kBones) {
    const double d = squared_distance_to_segment(point, joints[bone.from], joints[bone.to]);
    if (d < best) {
      best = d;
      nearest = &bone;
    }
  }
  if (!nearest->split) return nearest->part;
  const Vec3 side = left_to_right(joints);
  const bool right = dot(point - joints[nearest->from], side) > 0;
  return static_cast<BodyPart>(nearest->part + (right ? 1 : 0));
}

}  // namespace puppet::trainer::tracker
