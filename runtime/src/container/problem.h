// Why a file (a model, a tracker) was refused: a puppet_status and a sentence that says what
// and where ("section 3 (skeleton): joint 7: parent 9 is not lower than 7"), built without
// libc into a fixed buffer (the runtime has no snprintf). Text past the buffer is cut, never
// overrun.
#pragma once

#include <stdint.h>

#include "puppet/puppet.h"

namespace puppet::rt::container {

struct Problem {
  puppet_status status = PUPPET_OK;
  char text[PUPPET_MESSAGE_BYTES] = {};
  uint32_t length = 0;

  // Starts the message of a refusal (replacing any earlier one).
  Problem& refuse(puppet_status why);
  Problem& add(const char* piece);
  Problem& add(uint32_t value);
  Problem& add_signed(int32_t value);
};

}  // namespace puppet::rt::container
