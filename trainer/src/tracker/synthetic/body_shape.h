// A parametric body for synthetic depth: the Kinect v1 skeleton's bone lengths and the
// sizes of the volumes laid around it (body_volumes.h), sampled from ranges that cover
// children (about 1 m) to tall adults (about 2 m), thin to heavy builds and loose clothes.
//
// Lengths are the skeleton's as a Kinect-style tracker reports it (joint centre to joint
// centre), not anatomical ones: a pose retargeted to the body keeps its bone directions and
// takes these lengths. The default proportions and girths are the ones measured against the
// real MSR Action3D silhouettes and their reference skeletons (docs/tracker/synthetic.md).
#pragma once

#include <array>
#include <cstdint>

#include "tracker/random_stream.h"

namespace puppet::trainer::tracker::synthetic {

struct BodyShape {
  double height_mm = 1750;  // standing, floor to crown
  // The bone ending at joint j (Kinect v1 order), mm; [HipCenter] is 0. Left and right
  // bones are equal.
  std::array<double, 20> bone_mm{};

  // Half-sizes of the body, mm (the volumes' radii). Widths are across the body (left-right),
  // depths front to back. The defaults are the girths fitted to the real silhouettes of MSR
  // Action3D's subjects (docs/tracker/synthetic.md): clothed people as a Kinect-like sensor
  // sees them, a little wider than the body itself.
  double head_half_width = 60, head_half_depth = 73, head_half_height = 84;
  // How far the head's centre lies below the head joint, along the neck: the reference
  // tracker puts the joint in the upper half of the head.
  double head_drop_mm = 45;
  double neck_radius = 55;
  double chest_half_width = 187, chest_half_depth = 141;
  double waist_half_width = 159, waist_half_depth = 128;
  double pelvis_half_width = 187, pelvis_half_depth = 141;
  double shoulder_radius = 81;  // the upper arm at the shoulder, and the shoulder's cap
  double elbow_radius = 62, wrist_radius = 29;
  double hand_half_width = 45, hand_half_thickness = 22, hand_extra_mm = 40;  // past the hand joint
  double thigh_radius = 118, knee_radius = 81, ankle_radius = 33;
  // The thigh's solid starts this far in from the hip joint, toward the midline: the
  // reference tracker puts its hip joints near the silhouette's sides.
  double thigh_inset_mm = 92;
  double foot_half_width = 45, foot_half_height = 35, foot_extra_mm = 40;  // past the foot joint

  // Loose clothes: added to the torso, arm and leg radii (not the head, hands, feet).
  double clothing_mm = 0;
  // A skirt or coat: 0 for none, else how far down the thighs it reaches (0..1 of the thigh)
  // and how much wider than the hips it flares at the hem.
  double skirt_length = 0, skirt_flare_mm = 0;
};

// The range each body parameter is sampled from: uniform in [lo, hi] unless said otherwise.
struct Range {
  double lo = 0, hi = 0;
  double sample(RandomStream& r) const { return r.uniform(lo, hi); }
};

struct BodyRanges {
  Range height_mm{1000, 2000};
  // Each bone group's length as a factor on the proportions of an adult of that height
  // (torso: spine and neck bones; shoulders: the clavicle bones; hips: hip centre to hip).
  Range torso_length{0.87, 1.19}, arm_length{0.92, 1.08}, leg_length{0.93, 1.07};
  Range shoulder_width{0.85, 1.15}, hip_width{0.6, 1.2}, head_length{0.85, 1.15};
  Range foot_length{0.85, 1.25};
  // Build: a factor on every girth (from slim, bare-armed people to heavier than the average
  // of the real subjects), then each girth group alone.
  Range build{0.7, 1.2};
  Range torso_girth{0.9, 1.15}, limb_girth{0.88, 1.15}, torso_depth{0.88, 1.2};
  Range head_size{0.78, 1.22}, head_drop_mm{25, 70}, thigh_inset_mm{20, 160};
  Range clothing_mm{0, 20};
  double skirt_probability = 0.1;
  Range skirt_length{0.4, 1.0}, skirt_flare_mm{20, 120};
};

// The bone lengths of an adult of `height_mm` with average proportions (children's heads are
// relatively larger and their legs shorter: the proportions shift with height).
std::array<double, 20> average_bones(double height_mm);

// An average body of the given height (the girths scaled with it).
BodyShape average_body(double height_mm);

// One body from the ranges. Deterministic in `random`'s state.
BodyShape sample_body(const BodyRanges& ranges, RandomStream& random);

}  // namespace puppet::trainer::tracker::synthetic
