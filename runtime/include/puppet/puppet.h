/* puppet runtime: public C API.
 * Fixed-point, allocation-free, dependency-free evaluation of a puppet model.
 * This header grows with the runtime; today it carries the version. */
#ifndef PUPPET_PUPPET_H
#define PUPPET_PUPPET_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define PUPPET_VERSION_MAJOR 0
#define PUPPET_VERSION_MINOR 1
#define PUPPET_VERSION_PATCH 0

/* "0.1.0": a static string, never freed. */
const char* puppet_version_string(void);

#ifdef __cplusplus
}
#endif

#endif /* PUPPET_PUPPET_H */
