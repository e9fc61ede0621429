// The contents as a model file: the sections in FORMAT.md's order, through the runtime's own
// container writer (runtime/src/model/assemble_model.h), so header, table, padding and
// checksum are written by the one piece of code that defines them.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "export/model_bytes.h"
#include "export/model_contents.h"

namespace puppet::trainer {

// Throws std::invalid_argument when the model would pass the format's 16 MiB.
ModelBytes assemble_contents(const ModelContents& contents, std::vector<SectionSize>* sizes);

}  // namespace puppet::trainer
