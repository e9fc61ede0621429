#include "container/open_container.h"

namespace puppet::rt::container {

bool open_container(const ContainerFormat& format, const void* bytes, size_t size, Container* out,
                    Problem* problem) {
  if (!bytes || !out) {
    problem->refuse(PUPPET_ERROR_NULL_ARGUMENT).add("no ").add(format.noun).add(" given");
    return false;
  }
  if ((reinterpret_cast<uintptr_t>(bytes) & (kAlignment - 1)) != 0) {
    problem->refuse(PUPPET_ERROR_MISALIGNED)
        .add("the ")
        .add(format.noun)
        .add("'s bytes must start on an 8-byte boundary");
    return false;
  }
  Container c;
  if (!check_header(format, static_cast<const uint8_t*>(bytes), size, &c, problem) ||
      !check_checksum(c, problem) || !check_section_table(format, c, problem)) {
    return false;
  }
  *out = c;
  return true;
}

}  // namespace puppet::rt::container
