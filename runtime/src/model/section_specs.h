// What the section table may hold: each known section id, its name (for messages) and the
// size of its records. The generic checks (open_model.cpp) use it to refuse unknown ids and
// to hold every fixed-record section to size == count * record size.
#pragma once

#include <stdint.h>

namespace puppet::rt::model {

struct SectionSpec {
  uint32_t id;
  const char* name;
  uint32_t record_size;  // 0: records of their own shape (checked by the section's check)
  uint32_t max_count;
};

// nullptr for an id this format version does not define.
const SectionSpec* find_section_spec(uint32_t id);
// The section's name, or "unknown".
const char* section_name(uint32_t id);

}  // namespace puppet::rt::model
