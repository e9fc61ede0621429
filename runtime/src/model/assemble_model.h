// The model file's container, written (container/assemble_container.h with the model's
// magic, version and limits): the trainer's export fills the sections' records and calls it
// (so does a test that needs a model without the trainer). No heap: the caller gives the
// buffer.
#pragma once

#include <stddef.h>
#include <stdint.h>

#include "container/assemble_container.h"

namespace puppet::rt::model {

using container::SectionInput;

// The model's total size for these sections, in this order; 0 when there are more than
// kMaxSections or the total would pass kMaxModelBytes.
uint32_t assembled_size(const SectionInput* sections, uint32_t section_count);

// Writes the model into `out` (8-byte aligned, at least assembled_size bytes) and returns its
// size; returns 0 and writes nothing when the sizes are refused or `out` is too small.
uint32_t assemble_model(const SectionInput* sections, uint32_t section_count, void* out,
                        size_t capacity);

}  // namespace puppet::rt::model
