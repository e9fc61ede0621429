// "Lop", the project's own sample creature: a long-eared, four-legged, tailed animal that is
// nothing like a person. Its rig and clips are made here from a few lines of geometry and
// periodic functions, so the sample ships no third-party data.
//
// Creature space: +Y up, +Z forward (glTF's convention), so its left side is +X.
// Millimetres; about 0.6 m long and 0.55 m to the ear tips.
#pragma once

#include <vector>

#include "model/motion.h"

namespace puppet::sample {

formats::Skeleton lop_skeleton();

// Clips, all at `fps`:
//   Idle      2 s loop: breathing, slow ear sway, lazy tail.
//   Walk      1 s loop: a four-beat walk, diagonal legs together, head bob, tail swing.
//   EarsRaise ears from hanging down the back (0) to upright (1) and back, following
//             `ear_lift` (one value per frame, 0..1): the keyframes paired with a
//             performer raising and lowering the hands.
//   HeadTilt  the head rolls with `tilt` (per frame, -1 left .. 1 right): paired with a lean.
formats::Motion lop_idle(const formats::Skeleton& s, double fps);
formats::Motion lop_walk(const formats::Skeleton& s, double fps);
formats::Motion lop_ears_raise(const formats::Skeleton& s, const std::vector<double>& ear_lift,
                               double fps);
formats::Motion lop_head_tilt(const formats::Skeleton& s, const std::vector<double>& tilt,
                              double fps);

}  // namespace puppet::sample
