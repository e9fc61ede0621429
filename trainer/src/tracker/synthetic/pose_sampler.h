// Poses sampled within a human body's joint limits, for the parts of pose space recordings
// cover thinly: arms anywhere they can go (raised, crossed, forward, behind), bent elbows and
// knees, kicks forward and to the side, crouches, bends, leans and twists. Each pose mixes a
// style per body region (relaxed or free arms, standing, stepping, kicking or crouching
// legs, upright, leaning or bending torso), so ordinary poses stay common.
//
// The pose is facing (posing.h) with an average adult's bone lengths; the renderer
// retargets it to each body.
#pragma once

#include "tracker/body_parts.h"
#include "tracker/random_stream.h"

namespace puppet::trainer::tracker::synthetic {

// How often each style comes up (each group's shares need not sum to 1; the rest is the
// group's ordinary style: relaxed arms, standing legs, upright torso).
struct PoseStyles {
  double free_arm = 0.75;      // per arm: anywhere within its limits
  double mirrored_arms = 0.2;  // the right arm does what the left does (clap, both up)
  double stepping = 0.2, kicking = 0.15, crouching = 0.12;
  double leaning = 0.2, bending = 0.15;
};

Joints sample_pose(const PoseStyles& styles, RandomStream& random);

}  // namespace puppet::trainer::tracker::synthetic
