#include "container/problem.h"

namespace puppet::rt::container {

Problem& Problem::refuse(puppet_status why) {
  status = why;
  length = 0;
  text[0] = '\0';
  return *this;
}

Problem& Problem::add(const char* piece) {
  // One byte stays for the terminator.
  while (piece && *piece && length + 1 < PUPPET_MESSAGE_BYTES) text[length++] = *piece++;
  text[length] = '\0';
  return *this;
}

Problem& Problem::add(uint32_t value) {
  char digits[11];
  int n = 0;
  do {
    // value % 10 without a division: the runtime has none (docs/runtime/fixed-point.md).
    const uint32_t tenth = static_cast<uint32_t>((uint64_t{value} * 0xCCCCCCCDu) >> 35);
    digits[n++] = static_cast<char>('0' + (value - tenth * 10));
    value = tenth;
  } while (value != 0);
  char piece[12];
  for (int i = 0; i < n; ++i) piece[i] = digits[n - 1 - i];
  piece[n] = '\0';
  return add(piece);
}

Problem& Problem::add_signed(int32_t value) {
  if (value >= 0) return add(static_cast<uint32_t>(value));
  add("-");
  // The magnitude of INT32_MIN is 2^31, which uint32 holds.
  return add(0u - static_cast<uint32_t>(value));
}

}  // namespace puppet::rt::container
