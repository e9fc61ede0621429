// Opening a model: every check before any use (models/FORMAT.md, "Validation"). In order:
// the container's (container/open_container.h: the pointer and its alignment, the header,
// the CRC-32 of the payload, the section table, each section's size against its record
// count), and then
// every section's contents and cross-references (indices against the counts they index).
// Any byte string either opens or is refused with a status and a message; no byte outside
// [bytes, bytes + size) is read, and none inside before the checks that cover it.
#pragma once

#include <stddef.h>

#include "container/problem.h"
#include "model/model_view.h"

namespace puppet::rt::model {

using container::Problem;

// True and `view` filled when the model is valid; false with `problem` filled otherwise
// (`view` is then left as it was).
bool open_model(const void* bytes, size_t size, ModelView* view, Problem* problem);

}  // namespace puppet::rt::model
