// Opening a model: every check before any use (models/FORMAT.md, "Validation"). In order:
// the pointer and its alignment, the header (magic, version, sizes, reserved fields), the
// CRC-32 of the payload, the section table (known ids, each once, in offset order, aligned,
// inside the file, zero padding), each section's size against its record count, and then
// every section's contents and cross-references (indices against the counts they index).
// Any byte string either opens or is refused with a status and a message; no byte outside
// [bytes, bytes + size) is read, and none inside before the checks that cover it.
#pragma once

#include <stddef.h>

#include "model/model_view.h"
#include "model/problem.h"

namespace puppet::rt::model {

// True and `view` filled when the model is valid; false with `problem` filled otherwise
// (`view` is then left as it was).
bool open_model(const void* bytes, size_t size, ModelView* view, Problem* problem);

// The header alone, for a summary of a model that fails later: the format version (0.0 when
// the bytes are too short or not a model) and the total size it states.
struct HeaderSummary {
  uint16_t major = 0, minor = 0;
  uint32_t total_size = 0;
  uint16_t sections = 0;
};
HeaderSummary read_header_summary(const void* bytes, size_t size);

}  // namespace puppet::rt::model
