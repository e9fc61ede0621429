#include "tracker/synthetic/body_volumes.h"

#include <cmath>
#include <initializer_list>

#include "model/joint_sets.h"
#include "tracker/synthetic/vectors.h"

namespace puppet::trainer::tracker::synthetic {
namespace {

using formats::Vec3;
namespace kv1 = formats::kv1;

std::uint32_t bits(std::initializer_list<BodyPart> parts) {
  std::uint32_t b = 0;
  for (BodyPart p : parts) b |= 1u << p;
  return b;
}

Volume tagged(Volume v, BodyPart part, std::uint32_t accepts, std::uint32_t adjoining) {
  v.part = part;
  v.accepts = accepts | (1u << part);
  v.adjoining = adjoining & ~v.accepts;
  return v;
}

// Where the torso's solids take their axes from.
struct TorsoFrame {
  Vec3 shoulders, hips;              // midpoints of the shoulder and hip joints
  Vec3 up;                           // hips to shoulders
  Vec3 chest_across, pelvis_across;  // toward the person's right, perpendicular to `up`
};

TorsoFrame torso_frame(const Joints& j) {
  TorsoFrame f;
  f.shoulders = (j[kv1::ShoulderLeft] + j[kv1::ShoulderRight]) * 0.5;
  f.hips = (j[kv1::HipLeft] + j[kv1::HipRight]) * 0.5;
  f.up = unit_or(f.shoulders - f.hips,
                 unit_or(j[kv1::ShoulderCenter] - j[kv1::HipCenter], Vec3{0, 1, 0}));
  const Vec3 fallback = unit_or(without(Vec3{1, 0, 0}, f.up), Vec3{0, 0, 1});
  f.chest_across = unit_or(without(j[kv1::ShoulderRight] - j[kv1::ShoulderLeft], f.up), fallback);
  f.pelvis_across = unit_or(without(j[kv1::HipRight] - j[kv1::HipLeft], f.up), f.chest_across);
  return f;
}

struct Side {
  int shoulder, elbow, wrist, hand, hip, knee, ankle, foot;
  BodyPart shoulder_part, upper_arm, forearm, hand_part, hip_part, thigh, shin, foot_part;
};
constexpr Side kLeft{kv1::ShoulderLeft, kv1::ElbowLeft, kv1::WristLeft, kv1::HandLeft,
                     kv1::HipLeft,      kv1::KneeLeft,  kv1::AnkleLeft, kv1::FootLeft,
                     kShoulderLeft,     kUpperArmLeft,  kForearmLeft,   kHandLeft,
                     kHipLeft,          kThighLeft,     kShinLeft,      kFootLeft};
constexpr Side kRight{kv1::ShoulderRight, kv1::ElbowRight, kv1::WristRight, kv1::HandRight,
                      kv1::HipRight,      kv1::KneeRight,  kv1::AnkleRight, kv1::FootRight,
                      kShoulderRight,     kUpperArmRight,  kForearmRight,   kHandRight,
                      kHipRight,          kThighRight,     kShinRight,      kFootRight};

void add_limbs(const BodyShape& b, const Joints& j, const TorsoFrame& torso, const Side& s,
               std::vector<Volume>& out) {
  const double cloth = b.clothing_mm;
  const Vec3 &sh = j[s.shoulder], &el = j[s.elbow], &wr = j[s.wrist], &ha = j[s.hand];
  const std::uint32_t chest = bits({kTorsoUpperLeft, kTorsoUpperRight});
  out.push_back(tagged(round_cone(sh, sh, b.shoulder_radius + cloth, b.shoulder_radius + cloth),
                       s.shoulder_part, bits({s.upper_arm}), chest));
  out.push_back(tagged(round_cone(sh, el, b.shoulder_radius + cloth, b.elbow_radius + cloth),
                       s.upper_arm, 0, chest | bits({s.shoulder_part, s.forearm})));
  out.push_back(tagged(round_cone(el, wr, b.elbow_radius + cloth, b.wrist_radius + 0.5 * cloth),
                       s.forearm, 0, bits({s.upper_arm, s.hand_part})));
  // The hand: flat, its breadth in the plane the elbow bends in (a hand held thumb up).
  const Vec3 hand_dir = unit_or(ha - wr, unit_or(wr - el, -torso.up));
  const Vec3 hinge = formats::cross(unit_or(el - sh, -torso.up), hand_dir);
  const Vec3 breadth = formats::dot(hinge, hinge) > 1e-4
                           ? formats::cross(hinge, hand_dir)
                           : formats::cross(torso.chest_across, hand_dir);
  out.push_back(tagged(
      elliptic_round_cone(wr, ha + hand_dir * b.hand_extra_mm, 0.8 * b.hand_half_width,
                          b.hand_half_width, breadth, b.hand_half_thickness / b.hand_half_width, 1),
      s.hand_part, 0, bits({s.forearm})));

  const Vec3 &kn = j[s.knee], &an = j[s.ankle], &ft = j[s.foot];
  const Vec3 hip_mid = (j[kv1::HipLeft] + j[kv1::HipRight]) * 0.5;
  const Vec3 hp = j[s.hip] + unit_or(hip_mid - j[s.hip], Vec3{}) * b.thigh_inset_mm;
  out.push_back(tagged(round_cone(hp, kn, b.thigh_radius + cloth, b.knee_radius + cloth), s.thigh,
                       bits({s.hip_part}), bits({kTorsoLowerLeft, kTorsoLowerRight, s.shin})));
  out.push_back(tagged(round_cone(kn, an, b.knee_radius + cloth, b.ankle_radius + cloth), s.shin, 0,
                       bits({s.thigh, s.foot_part})));
  // The foot: from the heel, a little behind and below the ankle, to past the foot joint,
  // broad across and low.
  const Vec3 shin_dir = unit_or(an - kn, -torso.up);
  const Vec3 foot_dir =
      unit_or(ft - an, without(formats::cross(torso.pelvis_across, torso.up), shin_dir));
  const Vec3 heel = an + shin_dir * (0.5 * b.ankle_radius) - foot_dir * (0.6 * b.ankle_radius);
  out.push_back(
      tagged(elliptic_round_cone(heel, ft + foot_dir * b.foot_extra_mm, 0.85 * b.foot_half_width,
                                 b.foot_half_width, torso.pelvis_across,
                                 b.foot_half_height / b.foot_half_width, 1),
             s.foot_part, 0, bits({s.shin})));
}

}  // namespace

std::vector<Volume> body_volumes(const BodyShape& b, const Joints& j) {
  std::vector<Volume> out;
  out.reserve(20);
  const TorsoFrame t = torso_frame(j);
  const double cloth = b.clothing_mm;
  const std::uint32_t torso_parts =
      bits({kTorsoUpperLeft, kTorsoUpperRight, kTorsoLowerLeft, kTorsoLowerRight, kShoulderLeft,
            kShoulderRight, kHipLeft, kHipRight});
  const std::uint32_t upper_arms = bits({kUpperArmLeft, kUpperArmRight});
  const std::uint32_t thighs = bits({kThighLeft, kThighRight});

  // Torso: the chest piece from the waist to just under the shoulders' line, with a flat
  // cap whose top lies a little above that line; the pelvis piece from below the hip
  // joints to the waist. Each piece's end cap at the waist lies inside the other piece.
  const double chest_w = b.chest_half_width + cloth, chest_d = b.chest_half_depth + cloth;
  const double waist_w = b.waist_half_width + cloth, waist_d = b.waist_half_depth + cloth;
  const double pelvis_w = b.pelvis_half_width + cloth, pelvis_d = b.pelvis_half_depth + cloth;
  constexpr double kChestCap = 0.35, kPelvisCap = 0.5, kWaistAt = 0.45;
  const Vec3 waist = t.hips + (t.shoulders - t.hips) * kWaistAt;
  const Vec3 chest_top = t.shoulders + t.up * (0.2 * b.shoulder_radius - kChestCap * chest_w);
  out.push_back(
      tagged(elliptic_round_cone(waist, chest_top, waist_w, chest_w, t.chest_across,
                                 0.5 * (chest_d / chest_w + waist_d / waist_w), kChestCap),
             kTorsoUpperLeft, torso_parts, upper_arms | bits({kHead})));
  const Vec3 pelvis_bottom = t.hips - t.up * (0.25 * pelvis_w);
  out.push_back(tagged(elliptic_round_cone(pelvis_bottom, waist, pelvis_w, waist_w, t.pelvis_across,
                                           pelvis_d / pelvis_w, kPelvisCap),
                       kTorsoLowerLeft, torso_parts, thighs));

  // Neck and head: the head an ellipsoid below the head joint, upright along the neck.
  const Vec3 head_up = unit_or(j[kv1::Head] - t.shoulders, t.up);
  const Vec3 head_across = unit_or(without(t.chest_across, head_up), t.chest_across);
  const Vec3 head_depth = formats::cross(head_across, head_up);
  const Vec3 neck_base = t.shoulders + t.up * (0.3 * b.shoulder_radius);
  const Vec3 head_centre = j[kv1::Head] - head_up * b.head_drop_mm;
  const Vec3 neck_top = head_centre - head_up * (0.5 * b.head_half_height);
  out.push_back(tagged(round_cone(neck_base, neck_top, b.neck_radius, 0.9 * b.neck_radius), kHead,
                       bits({kTorsoUpperLeft, kTorsoUpperRight, kShoulderLeft, kShoulderRight}),
                       0));
  out.push_back(tagged(ellipsoid(head_centre, head_across, head_up, head_depth,
                                 {b.head_half_width, b.head_half_height, b.head_half_depth}),
                       kHead, 0,
                       bits({kTorsoUpperLeft, kTorsoUpperRight, kShoulderLeft, kShoulderRight})));

  add_limbs(b, j, t, kLeft, out);
  add_limbs(b, j, t, kRight, out);

  if (b.skirt_length > 0) {
    const Vec3 knees = (j[kv1::KneeLeft] + j[kv1::KneeRight]) * 0.5;
    const Vec3 hem = t.hips + (knees - t.hips) * b.skirt_length;
    out.push_back(tagged(elliptic_round_cone(t.hips, hem, pelvis_w, pelvis_w + b.skirt_flare_mm,
                                             t.pelvis_across, pelvis_d / pelvis_w, 0.3),
                         kHipLeft, torso_parts | thighs, bits({kShinLeft, kShinRight})));
  }
  return out;
}

}  // namespace puppet::trainer::tracker::synthetic
