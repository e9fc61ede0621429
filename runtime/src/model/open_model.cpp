#include "model/open_model.h"

#include "model/opening.h"

namespace puppet::rt::model {

bool open_model(const void* bytes, size_t size, ModelView* view, Problem* problem) {
  if (!bytes || !view || !problem) {
    if (problem) problem->refuse(PUPPET_ERROR_NULL_ARGUMENT).add("no model given");
    return false;
  }
  if ((reinterpret_cast<uintptr_t>(bytes) & (kModelAlignment - 1)) != 0) {
    problem->refuse(PUPPET_ERROR_MISALIGNED)
        .add("the model's bytes must start on an 8-byte boundary");
    return false;
  }
  Opening o;
  o.bytes = static_cast<const uint8_t*>(bytes);
  o.problem = problem;
  // Each check may rely on everything the ones before it accepted.
  const bool ok = check_header(o, size) && check_checksum(o) && check_section_table(o) &&
                  check_strings(o) && check_settings(o) && check_skeleton(o) && check_clips(o) &&
                  check_classes(o) && check_user_bones(o) && check_regression(o) &&
                  check_synthesis(o) && check_classifier(o);
  if (!ok) return false;
  problem->refuse(PUPPET_OK).add("ok");
  *view = o.view;
  return true;
}

}  // namespace puppet::rt::model
