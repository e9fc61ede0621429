/* FNV-1a 64 over bytes, and over an int32 as its four little-endian bytes whatever the
 * target's byte order: the fingerprint every clip run (the model's, the tracker's) prints,
 * so equal fingerprints on two targets mean equal output bits. */
#ifndef PUPPET_EXAMPLE_FINGERPRINT_H
#define PUPPET_EXAMPLE_FINGERPRINT_H

#include <stddef.h>
#include <stdint.h>

#define PUPPET_FNV_OFFSET 0xcbf29ce484222325ull

static inline uint64_t fnv1a_bytes(uint64_t hash, const uint8_t* bytes, size_t size) {
  for (size_t i = 0; i < size; ++i) {
    hash ^= bytes[i];
    hash *= 0x100000001b3ull;
  }
  return hash;
}

static inline uint64_t fnv1a_i32(uint64_t hash, int32_t value) {
  const uint32_t u = (uint32_t)value;
  const uint8_t bytes[4] = {(uint8_t)u, (uint8_t)(u >> 8), (uint8_t)(u >> 16), (uint8_t)(u >> 24)};
  return fnv1a_bytes(hash, bytes, 4);
}

#endif /* PUPPET_EXAMPLE_FINGERPRINT_H */
