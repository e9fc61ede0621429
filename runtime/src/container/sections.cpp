// Finding a section once the table is checked, and the messages that name one.
#include "container/open_container.h"

namespace puppet::rt::container {

const SectionSpec* find_section_spec(const ContainerFormat& format, uint32_t id) {
  for (uint32_t i = 0; i < format.spec_count; ++i) {
    if (format.specs[i].id == id) return &format.specs[i];
  }
  return nullptr;
}

const char* section_name(const ContainerFormat& format, uint32_t id) {
  const SectionSpec* spec = find_section_spec(format, id);
  return spec ? spec->name : "unknown";
}

SectionBytes find_section(const Container& c, uint32_t id) {
  SectionBytes s;
  for (uint32_t i = 0; i < c.header->section_count; ++i) {
    const SectionEntry& e = c.table[i];
    if (e.id == id) {
      s.data = c.bytes + e.offset;
      s.size = e.size;
      s.count = e.count;
    }
  }
  return s;
}

bool require_section(const ContainerFormat& format, const Container& c, uint32_t id, uint32_t count,
                     SectionBytes* out, Problem* problem) {
  *out = find_section(c, id);
  if (out->data && out->count == count) return true;
  problem->refuse(PUPPET_ERROR_SECTION_CONTENT)
      .add("the ")
      .add(format.noun)
      .add(" needs section ")
      .add(id)
      .add(" (")
      .add(section_name(format, id))
      .add(") with ")
      .add(count)
      .add(" records, it has ")
      .add(out->data ? out->count : 0);
  return false;
}

Problem& refuse_in(const ContainerFormat& format, uint32_t id, Problem* problem,
                   puppet_status why) {
  return problem->refuse(why)
      .add("section ")
      .add(id)
      .add(" (")
      .add(section_name(format, id))
      .add("): ");
}

}  // namespace puppet::rt::container
