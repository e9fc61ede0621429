// The settings record: the counts every other section is held to, and the frame's settings.
#include "model/opening.h"

namespace puppet::rt::model {

bool check_settings(Opening& o) {
  SectionBytes s;
  if (!o.require(kSectionSettings, 1, &s)) return false;
  const ModelSettings& m = *reinterpret_cast<const ModelSettings*>(s.data);
  if (m.user_joint_set != kUserJointSetKinectV1) {
    o.refuse_in(kSectionSettings)
        .add("user joint set ")
        .add(uint32_t{m.user_joint_set})
        .add(", only 1 (Kinect v1) is defined");
    return false;
  }
  if ((m.flags & ~kSettingsMirror) != 0 || m.reserved0 != 0 || m.reserved1 != 0) {
    o.refuse_in(kSectionSettings).add("unknown flags or a reserved field not 0");
    return false;
  }
  if (m.character_joints == 0) {
    o.refuse_in(kSectionSettings).add("the character has no joints");
    return false;
  }
  if (m.idle_class != kNoClass && m.idle_class >= m.classes) {
    o.refuse_in(kSectionSettings)
        .add("idle class ")
        .add(uint32_t{m.idle_class})
        .add(" of ")
        .add(uint32_t{m.classes});
    return false;
  }
  if (m.frame_rate == 0 || m.frame_rate > 1000) {
    o.refuse_in(kSectionSettings)
        .add("frame rate ")
        .add(uint32_t{m.frame_rate})
        .add(", expected 1 to 1000");
    return false;
  }
  if (m.max_step_q28 <= 0 || m.max_step_q28 > kPiQ28 || m.max_step_mm <= 0) {
    o.refuse_in(kSectionSettings).add("the blend limit per frame must be above 0 (and at most pi)");
    return false;
  }
  if (m.name >= o.view.strings.count) {
    o.refuse_in(kSectionSettings)
        .add("name is string ")
        .add(uint32_t{m.name})
        .add(" of ")
        .add(o.view.strings.count);
    return false;
  }
  o.view.settings = &m;
  return true;
}

}  // namespace puppet::rt::model
