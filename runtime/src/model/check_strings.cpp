// The strings section: count uint32 offsets, then the strings back to back, each ended by
// a NUL; string 0 starts right after the offsets, each next one right after the previous
// NUL, and the last NUL is the section's last byte. Packed this way the check is one pass.
#include "model/opening.h"

namespace puppet::rt::model {

bool check_strings(Opening& o) {
  const SectionBytes s = o.section(kSectionStrings);
  if (!s.data) {
    o.problem->refuse(PUPPET_ERROR_SECTION_CONTENT).add("the model has no strings section");
    return false;
  }
  const uint64_t table_bytes = uint64_t{s.count} * 4;
  if (table_bytes > s.size) {
    o.refuse_in(kSectionStrings)
        .add(s.count)
        .add(" offsets do not fit in ")
        .add(s.size)
        .add(" bytes");
    return false;
  }
  const uint32_t* offsets = reinterpret_cast<const uint32_t*>(s.data);
  uint32_t next = static_cast<uint32_t>(table_bytes);
  for (uint32_t i = 0; i < s.count; ++i) {
    if (offsets[i] != next) {
      o.refuse_in(kSectionStrings)
          .add("string ")
          .add(i)
          .add(" starts at ")
          .add(offsets[i])
          .add(", expected ")
          .add(next)
          .add(" (strings follow each other)");
      return false;
    }
    while (next < s.size && s.data[next] != 0) ++next;
    if (next == s.size) {
      o.refuse_in(kSectionStrings).add("string ").add(i).add(" has no terminating NUL");
      return false;
    }
    ++next;  // past the NUL
  }
  if (next != s.size) {
    o.refuse_in(kSectionStrings).add(s.size - next).add(" bytes after the last string");
    return false;
  }
  o.view.strings = s;
  return true;
}

}  // namespace puppet::rt::model
