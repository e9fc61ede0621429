#include "read_file.h"

#include <stdio.h>
#include <stdlib.h>

unsigned char* read_whole_file(const char* program, const char* path, size_t* size) {
  FILE* f = fopen(path, "rb");
  if (f == NULL) {
    fprintf(stderr, "%s: cannot open %s\n", program, path);
    return NULL;
  }
  size_t capacity = 1 << 16, used = 0;
  unsigned char* bytes = malloc(capacity);
  for (;;) {
    if (bytes == NULL) break;
    used += fread(bytes + used, 1, capacity - used, f);
    if (used < capacity) break;
    capacity *= 2;
    unsigned char* grown = realloc(bytes, capacity);
    if (grown == NULL) free(bytes);
    bytes = grown;
  }
  const int failed = ferror(f);
  fclose(f);
  if (bytes == NULL || failed) {
    fprintf(stderr, "%s: cannot read %s\n", program, path);
    free(bytes);
    return NULL;
  }
  *size = used;
  return bytes;
}
