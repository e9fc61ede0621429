/* The hosted fingerprint programs' file reading: a whole file into malloc'd memory (8-byte
 * aligned, as the runtime reads models and tracker files). NULL, with the reason on stderr
 * under `program`'s name, when it cannot be read. */
#ifndef PUPPET_EXAMPLE_READ_FILE_H
#define PUPPET_EXAMPLE_READ_FILE_H

#include <stddef.h>

unsigned char* read_whole_file(const char* program, const char* path, size_t* size);

#endif /* PUPPET_EXAMPLE_READ_FILE_H */
