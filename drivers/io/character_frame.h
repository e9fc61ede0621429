// One output frame of the character, as every motion sink takes it (motion_sink.h): the pose
// of one runtime step (puppet_step) in the data model's terms, with the class in force and
// the blend state of that step. puppet-run makes it from the runtime's pose and trace
// (cli/runtime_frames.h); the OSC addresses are defined on it (io/osc_sink.h).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "model/geometry.h"

namespace puppet::drivers::io {

struct JointRotation {
  std::string name;        // the character's joint name, used in the OSC address
  formats::Quat rotation;  // local rotation (w, x, y, z)
};

struct CharacterFrame {
  std::uint32_t number = 0;           // frames before this one
  double time_s = 0;                  // since the first frame
  std::vector<JointRotation> joints;  // every joint, in the skeleton's order
  formats::Vec3 root_translation_mm;
  int class_index = -1;    // the class in force; -1: none (the rest pose)
  std::string class_name;  // its name; "" for none
  // The cross-fade after a class change: the weight the class in force has against the class
  // fading out, 0..1 (1: the class in force alone, as when no fade runs), and while it is
  // below 1 that class (-1 and "": none, or the rest pose).
  float blend_weight = 1;
  int fading_class_index = -1;
  std::string fading_class_name;
  float user_weight = 0;  // the largest weight with which the user drives a joint, 0..1
};

}  // namespace puppet::drivers::io
