// The class table and the joints each class owns outright.
#include "model/opening.h"

namespace puppet::rt::model {

bool check_classes(Opening& o) {
  const uint32_t n = o.view.settings->classes;
  const uint16_t idle = o.view.settings->idle_class;
  if (n == 0) {
    if (o.section(kSectionClasses).data || o.section(kSectionOwnedJoints).data) {
      o.problem->refuse(PUPPET_ERROR_SECTION_CONTENT)
          .add("the settings give no classes, yet there are class sections");
      return false;
    }
    return true;
  }
  SectionBytes s, owned;
  if (!o.require(kSectionClasses, n, &s) || !o.require(kSectionOwnedJoints, n, &owned)) {
    return false;
  }
  const ModelClass* classes = reinterpret_cast<const ModelClass*>(s.data);
  for (uint32_t k = 0; k < n; ++k) {
    const ModelClass& c = classes[k];
    if (!o.check_record(kSectionClasses, "class", k, c.name, c.flags, kClassIdle, c.reserved)) {
      return false;
    }
    if (((c.flags & kClassIdle) != 0) != (k == idle)) {
      o.refuse_in(kSectionClasses)
          .add("class ")
          .add(k)
          .add(": its idle flag disagrees with the settings' idle class");
      return false;
    }
    if (c.clip != kNoClip && c.clip >= o.view.clip_count) {
      o.refuse_in(kSectionClasses)
          .add("class ")
          .add(k)
          .add(": clip ")
          .add(uint32_t{c.clip})
          .add(" of ")
          .add(o.view.clip_count);
      return false;
    }
  }
  const uint32_t joints = o.view.settings->character_joints;
  const uint32_t words = (joints + 31) >> 5;
  if (owned.size != uint64_t{n} * words * 4) {
    o.refuse_in(kSectionOwnedJoints)
        .add(owned.size)
        .add(" bytes, expected ")
        .add(words)
        .add(" words for each of ")
        .add(n)
        .add(" classes");
    return false;
  }
  const uint32_t* mask = reinterpret_cast<const uint32_t*>(owned.data);
  // Bits past the last joint would own joints that do not exist.
  const uint32_t spare = words * 32 - joints;
  const uint32_t last_word_valid = spare == 0 ? 0xFFFFFFFFu : (0xFFFFFFFFu >> spare);
  for (uint32_t k = 0; k < n; ++k) {
    if ((mask[k * words + words - 1] & ~last_word_valid) != 0) {
      o.refuse_in(kSectionOwnedJoints).add("class ").add(k).add(" owns joints past the last one");
      return false;
    }
  }
  o.view.classes = classes;
  o.view.class_count = n;
  o.view.owned = mask;
  o.view.owned_words = words;
  return true;
}

}  // namespace puppet::rt::model
