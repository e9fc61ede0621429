// The model file's container, written: header, section table, the sections on 8-byte
// boundaries with zero padding, and the payload's CRC-32. The one writer of the layout that
// open_model reads; the trainer's export fills the sections' records and calls it (so does a
// test that needs a model without the trainer). No heap: the caller gives the buffer.
#pragma once

#include <stddef.h>
#include <stdint.h>

namespace puppet::rt::model {

struct SectionInput {
  uint32_t id;
  const void* data;  // `size` bytes of records (may be nullptr when size is 0)
  uint32_t size;
  uint32_t count;
};

// The model's total size for these sections, in this order; 0 when there are more than
// kMaxSections or the total would pass kMaxModelBytes.
uint32_t assembled_size(const SectionInput* sections, uint32_t section_count);

// Writes the model into `out` (8-byte aligned, at least assembled_size bytes) and returns its
// size; returns 0 and writes nothing when the sizes are refused or `out` is too small.
uint32_t assemble_model(const SectionInput* sections, uint32_t section_count, void* out,
                        size_t capacity);

}  // namespace puppet::rt::model
