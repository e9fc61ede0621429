#include "puppet/puppet.h"

#define PUPPET_STR2(x) #x
#define PUPPET_STR(x) PUPPET_STR2(x)

extern "C" const char* puppet_version_string(void) {
  return PUPPET_STR(PUPPET_VERSION_MAJOR) "." PUPPET_STR(PUPPET_VERSION_MINOR) "." PUPPET_STR(
      PUPPET_VERSION_PATCH);
}
