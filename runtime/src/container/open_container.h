// Opening a container: the checks every puppet file passes before its sections are read. In
// order: the pointer and its alignment, the header (magic, version, sizes, reserved fields),
// the CRC-32 of the payload, and the section table (known ids, each once, in offset order,
// aligned, inside the file, zero padding, each fixed-record section's size against its count).
// No byte outside [bytes, bytes + size) is read, and none inside before the checks that cover
// it. The format's own checks of each section's contents follow (model/, tracker/).
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "container/container_format.h"
#include "container/problem.h"

namespace puppet::rt::container {

// An opened container: every SectionEntry lies inside [bytes, bytes + total_size).
struct Container {
  const uint8_t* bytes = nullptr;
  uint32_t total_size = 0;  // <= the buffer's size
  const FileHeader* header = nullptr;
  const SectionEntry* table = nullptr;  // header->section_count entries
};

// True and `out` filled when the container is valid; false with `problem` filled otherwise.
bool open_container(const ContainerFormat& format, const void* bytes, size_t size, Container* out,
                    Problem* problem);

// The steps of open_container, each relying on the ones before it (check_header fills `c`).
bool check_header(const ContainerFormat& format, const uint8_t* bytes, size_t size, Container* c,
                  Problem* problem);
bool check_checksum(const Container& c, Problem* problem);
bool check_section_table(const ContainerFormat& format, const Container& c, Problem* problem);

// nullptr for an id the format does not define.
const SectionSpec* find_section_spec(const ContainerFormat& format, uint32_t id);
// The section's name, or "unknown".
const char* section_name(const ContainerFormat& format, uint32_t id);

// The section with this id (data nullptr when absent).
SectionBytes find_section(const Container& c, uint32_t id);
// The section, which must be there with `count` records; refuses otherwise ("the model needs
// section 3 (skeleton) with 6 records, it has 5").
bool require_section(const ContainerFormat& format, const Container& c, uint32_t id, uint32_t count,
                     SectionBytes* out, Problem* problem);
// Starts a message "section 3 (skeleton): " with the given status.
Problem& refuse_in(const ContainerFormat& format, uint32_t id, Problem* problem,
                   puppet_status why = PUPPET_ERROR_SECTION_CONTENT);

// The header alone, for a summary of a file that fails later: the format version (0.0 when
// the bytes are too short or not of this format) and the total size it states.
struct HeaderSummary {
  uint16_t major = 0, minor = 0;
  uint32_t total_size = 0;
  uint16_t sections = 0;
};
HeaderSummary read_header_summary(const ContainerFormat& format, const void* bytes, size_t size);

}  // namespace puppet::rt::container
