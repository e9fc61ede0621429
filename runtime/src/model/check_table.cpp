// The section table: known ids, each at most once, in increasing offset order, each section
// on an 8-byte boundary right after the previous one's padding, inside the file, with a
// size that matches its record count; the padding bytes are zero and the last section's
// padding ends the file. After this, every SectionBytes lies inside the model.
#include "model/opening.h"
#include "model/section_specs.h"

namespace puppet::rt::model {
namespace {

uint64_t aligned_up(uint64_t n) {
  return (n + kSectionAlignment - 1) & ~uint64_t{kSectionAlignment - 1};
}

bool zero_bytes(const uint8_t* bytes, uint64_t from, uint64_t to) {
  for (uint64_t i = from; i < to; ++i) {
    if (bytes[i] != 0) return false;
  }
  return true;
}

Problem& refuse_entry(Opening& o, uint32_t index, const SectionEntry& e) {
  return o.problem->refuse(PUPPET_ERROR_SECTION_TABLE)
      .add("section table entry ")
      .add(index)
      .add(" (id ")
      .add(e.id)
      .add(", ")
      .add(section_name(e.id))
      .add("): ");
}

}  // namespace

bool check_section_table(Opening& o) {
  const uint32_t n = o.view.header->section_count;
  uint64_t end = aligned_up(sizeof(FileHeader) + uint64_t{sizeof(SectionEntry)} * n);
  if (!zero_bytes(o.bytes, sizeof(FileHeader) + uint64_t{sizeof(SectionEntry)} * n, end)) {
    o.problem->refuse(PUPPET_ERROR_SECTION_TABLE)
        .add("padding after the section table is not zero");
    return false;
  }
  for (uint32_t i = 0; i < n; ++i) {
    const SectionEntry& e = o.view.table[i];
    const SectionSpec* spec = find_section_spec(e.id);
    if (!spec) {
      refuse_entry(o, i, e).add("no such section in format 1.0");
      return false;
    }
    for (uint32_t j = 0; j < i; ++j) {
      if (o.view.table[j].id == e.id) {
        refuse_entry(o, i, e).add("the section appears twice");
        return false;
      }
    }
    if (e.offset != end) {
      refuse_entry(o, i, e)
          .add("offset ")
          .add(e.offset)
          .add(", expected ")
          .add(static_cast<uint32_t>(end))
          .add(" (sections follow each other on 8-byte boundaries)");
      return false;
    }
    const uint64_t section_end = uint64_t{e.offset} + e.size;
    if (section_end > o.total_size) {
      refuse_entry(o, i, e)
          .add("ends at byte ")
          .add(static_cast<uint32_t>(section_end > 0xFFFFFFFFu ? 0xFFFFFFFFu : section_end))
          .add(", past the end of the model (")
          .add(o.total_size)
          .add(")");
      return false;
    }
    if (spec->record_size != 0 && uint64_t{e.count} * spec->record_size != e.size) {
      refuse_entry(o, i, e)
          .add(e.count)
          .add(" records of ")
          .add(spec->record_size)
          .add(" bytes do not make ")
          .add(e.size);
      return false;
    }
    if (e.count > spec->max_count) {
      refuse_entry(o, i, e).add(e.count).add(" records, at most ").add(spec->max_count);
      return false;
    }
    end = aligned_up(section_end);
    if (end > o.total_size || !zero_bytes(o.bytes, section_end, end)) {
      refuse_entry(o, i, e).add("the padding after the section is not zero or not there");
      return false;
    }
  }
  if (end != o.total_size) {
    o.problem->refuse(PUPPET_ERROR_SECTION_TABLE)
        .add("the sections end at byte ")
        .add(static_cast<uint32_t>(end))
        .add(", the model at ")
        .add(o.total_size);
    return false;
  }
  return true;
}

SectionBytes Opening::section(uint32_t id) const {
  SectionBytes s;
  for (uint32_t i = 0; i < view.header->section_count; ++i) {
    const SectionEntry& e = view.table[i];
    if (e.id == id) {
      s.data = bytes + e.offset;
      s.size = e.size;
      s.count = e.count;
    }
  }
  return s;
}

bool Opening::require(uint32_t id, uint32_t count, SectionBytes* out) {
  *out = section(id);
  if (out->data && out->count == count) return true;
  problem->refuse(PUPPET_ERROR_SECTION_CONTENT)
      .add("the model needs section ")
      .add(id)
      .add(" (")
      .add(section_name(id))
      .add(") with ")
      .add(count)
      .add(" records, it has ")
      .add(out->data ? out->count : 0);
  return false;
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
  return problem->refuse(why)
      .add("section ")
      .add(section_id)
      .add(" (")
      .add(section_name(section_id))
      .add("): ");
}

}  // namespace puppet::rt::model
