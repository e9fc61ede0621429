// The section table: known ids, each at most once, in increasing offset order, each section
// on an 8-byte boundary right after the previous one's padding, inside the file, with a
// size that matches its record count; the padding bytes are zero and the last section's
// padding ends the file. After this, every SectionBytes lies inside the file.
#include "container/open_container.h"

namespace puppet::rt::container {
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

Problem& refuse_entry(const ContainerFormat& format, Problem* problem, uint32_t index,
                      const SectionEntry& e) {
  return problem->refuse(PUPPET_ERROR_SECTION_TABLE)
      .add("section table entry ")
      .add(index)
      .add(" (id ")
      .add(e.id)
      .add(", ")
      .add(section_name(format, e.id))
      .add("): ");
}

}  // namespace

bool check_section_table(const ContainerFormat& format, const Container& c, Problem* problem) {
  const uint32_t n = c.header->section_count;
  uint64_t end = aligned_up(sizeof(FileHeader) + uint64_t{sizeof(SectionEntry)} * n);
  if (!zero_bytes(c.bytes, sizeof(FileHeader) + uint64_t{sizeof(SectionEntry)} * n, end)) {
    problem->refuse(PUPPET_ERROR_SECTION_TABLE).add("padding after the section table is not zero");
    return false;
  }
  for (uint32_t i = 0; i < n; ++i) {
    const SectionEntry& e = c.table[i];
    const SectionSpec* spec = find_section_spec(format, e.id);
    if (!spec) {
      refuse_entry(format, problem, i, e)
          .add("no such section in format ")
          .add(uint32_t{format.major})
          .add(".")
          .add(uint32_t{format.minor});
      return false;
    }
    for (uint32_t j = 0; j < i; ++j) {
      if (c.table[j].id == e.id) {
        refuse_entry(format, problem, i, e).add("the section appears twice");
        return false;
      }
    }
    if (e.offset != end) {
      refuse_entry(format, problem, i, e)
          .add("offset ")
          .add(e.offset)
          .add(", expected ")
          .add(static_cast<uint32_t>(end))
          .add(" (sections follow each other on 8-byte boundaries)");
      return false;
    }
    const uint64_t section_end = uint64_t{e.offset} + e.size;
    if (section_end > c.total_size) {
      refuse_entry(format, problem, i, e)
          .add("ends at byte ")
          .add(static_cast<uint32_t>(section_end > 0xFFFFFFFFu ? 0xFFFFFFFFu : section_end))
          .add(", past the end of the ")
          .add(format.noun)
          .add(" (")
          .add(c.total_size)
          .add(")");
      return false;
    }
    if (spec->record_size != 0 && uint64_t{e.count} * spec->record_size != e.size) {
      refuse_entry(format, problem, i, e)
          .add(e.count)
          .add(" records of ")
          .add(spec->record_size)
          .add(" bytes do not make ")
          .add(e.size);
      return false;
    }
    if (e.count > spec->max_count) {
      refuse_entry(format, problem, i, e)
          .add(e.count)
          .add(" records, at most ")
          .add(spec->max_count);
      return false;
    }
    end = aligned_up(section_end);
    if (end > c.total_size || !zero_bytes(c.bytes, section_end, end)) {
      refuse_entry(format, problem, i, e)
          .add("the padding after the section is not zero or not there");
      return false;
    }
  }
  if (end != c.total_size) {
    problem->refuse(PUPPET_ERROR_SECTION_TABLE)
        .add("the sections end at byte ")
        .add(static_cast<uint32_t>(end))
        .add(", the ")
        .add(format.noun)
        .add(" at ")
        .add(c.total_size);
    return false;
  }
  return true;
}

}  // namespace puppet::rt::container
