// The model's own helpers over the opened container: sections by id, the required ones, the
// checks every named record shares, and messages that start with the section.
#include "model/opening.h"
#include "container/open_container.h"
#include "model/section_specs.h"

namespace puppet::rt::model {

SectionBytes Opening::section(uint32_t id) const {
  return container::find_section(file, id);
}

bool Opening::require(uint32_t id, uint32_t count, SectionBytes* out) {
  return container::require_section(model_container(), file, id, count, out, problem);
}

bool Opening::check_record(uint32_t section_id, const char* what, uint32_t index, uint16_t name,
                           uint32_t flags, uint32_t known_flags, uint32_t reserved) {
  if (name >= view.strings.count) {
    refuse_in(section_id)
        .add(what)
        .add(" ")
        .add(index)
        .add(": name is string ")
        .add(uint32_t{name})
        .add(" of ")
        .add(view.strings.count);
    return false;
  }
  if ((flags & ~known_flags) != 0 || reserved != 0) {
    refuse_in(section_id)
        .add(what)
        .add(" ")
        .add(index)
        .add(": unknown flags or a reserved field not 0");
    return false;
  }
  return true;
}

Problem& Opening::refuse_in(uint32_t section_id, puppet_status why) {
  return container::refuse_in(model_container(), section_id, problem, why);
}

}  // namespace puppet::rt::model
