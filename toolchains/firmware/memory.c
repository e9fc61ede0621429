/* memcpy and memset: all the runtime needs from a C library. The firmware links no C
 * library (-nostdlib), so it brings its own; a board with newlib or picolibc can drop this
 * file. Built with -fno-builtin and -fno-tree-loop-distribute-patterns, or GCC would turn
 * these loops back into calls to themselves. */
#include <stddef.h>
#include <stdint.h>

void* memcpy(void* destination, const void* source, size_t size) {
  uint8_t* to = (uint8_t*)destination;
  const uint8_t* from = (const uint8_t*)source;
  while (size-- > 0) *to++ = *from++;
  return destination;
}

void* memset(void* destination, int value, size_t size) {
  uint8_t* to = (uint8_t*)destination;
  while (size-- > 0) *to++ = (uint8_t)value;
  return destination;
}
