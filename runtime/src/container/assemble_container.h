// A container, written: header, section table, the sections on 8-byte boundaries with zero
// padding, and the payload's CRC-32. The one writer of the layout open_container reads; the
// trainer's exports fill the sections' records and call it (so do the tests that need a file
// without the trainer). No heap: the caller gives the buffer.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "container/container_format.h"

namespace puppet::rt::container {

struct SectionInput {
  uint32_t id;
  const void* data;  // `size` bytes of records (may be nullptr when size is 0)
  uint32_t size;
  uint32_t count;
};

// The file's total size for these sections, in this order; 0 when there are more than the
// format's max_sections or the total would pass its max_bytes.
uint32_t assembled_size(const ContainerFormat& format, const SectionInput* sections,
                        uint32_t section_count);

// Writes the file into `out` (8-byte aligned, at least assembled_size bytes) with the format's
// magic and newest version, and returns its size; returns 0 and writes nothing when the sizes
// are refused or `out` is too small.
uint32_t assemble(const ContainerFormat& format, const SectionInput* sections,
                  uint32_t section_count, void* out, size_t capacity);

}  // namespace puppet::rt::container
