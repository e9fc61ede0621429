#include "model/assemble_model.h"

#include "model/section_specs.h"

namespace puppet::rt::model {

uint32_t assembled_size(const SectionInput* sections, uint32_t section_count) {
  return container::assembled_size(model_container(), sections, section_count);
}

uint32_t assemble_model(const SectionInput* sections, uint32_t section_count, void* out,
                        size_t capacity) {
  return container::assemble(model_container(), sections, section_count, out, capacity);
}

}  // namespace puppet::rt::model
