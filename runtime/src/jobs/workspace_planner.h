// Hands out the pieces of a workspace in order, each on an 8-byte boundary: the layouts of
// an instance (instance/workspace_layout.h) and of a tracker (tracker/tracker_layout.h) are
// planned with it. Their counts keep every total far inside uint32.
#pragma once

#include <stdint.h>

namespace puppet::rt {

struct WorkspacePlanner {
  uint32_t next = 0;
  // The offset of `bytes` more; the next piece starts at the following multiple of 8.
  uint32_t take(uint32_t bytes) {
    const uint32_t at = next;
    next = (next + bytes + 7u) & ~7u;
    return at;
  }
};

}  // namespace puppet::rt
