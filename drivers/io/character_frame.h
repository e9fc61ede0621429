// One output frame of the character: what the runtime will produce per input frame and the
// network sink streams. A desktop stand-in until the runtime's own output type exists; the
// OSC addresses are defined on it (docs/drivers/kinect.md, "OSC stream").
#pragma once

#include <string>
#include <vector>

#include "model/geometry.h"

namespace puppet::drivers::io {

struct JointRotation {
  std::string name;          // the character's joint name, used in the OSC address
  formats::Quat rotation;    // local rotation (w, x, y, z)
};

struct CharacterFrame {
  double time_s = 0;
  std::vector<JointRotation> joints;
  formats::Vec3 root_translation_mm;
  std::string class_name;    // the motion class the classifier chose
  float blend_weight = 0;    // 0..1, how much of that class is blended in
};

}  // namespace puppet::drivers::io
