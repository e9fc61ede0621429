// puppet_status_message: one static sentence per status.
#include "puppet/puppet.h"

extern "C" const char* puppet_status_message(puppet_status status) {
  switch (status) {
    case PUPPET_OK:
      return "ok";
    case PUPPET_ERROR_NULL_ARGUMENT:
      return "a required pointer is NULL";
    case PUPPET_ERROR_MISALIGNED:
      return "the model or the workspace does not start on an 8-byte boundary";
    case PUPPET_ERROR_TRUNCATED:
      return "the model is shorter than its header says (truncated)";
    case PUPPET_ERROR_BAD_MAGIC:
      return "not a puppet model";
    case PUPPET_ERROR_VERSION:
      return "the model's format version is not one this runtime reads";
    case PUPPET_ERROR_BAD_HEADER:
      return "the model's header is damaged";
    case PUPPET_ERROR_CHECKSUM:
      return "the model's checksum does not match (the file is damaged)";
    case PUPPET_ERROR_SECTION_TABLE:
      return "the model's section table is damaged";
    case PUPPET_ERROR_SECTION_CONTENT:
      return "a section of the model holds an invalid count, index or value";
    case PUPPET_ERROR_WORKSPACE_TOO_SMALL:
      return "the workspace is smaller than puppet_workspace_size says";
    case PUPPET_ERROR_BAD_ARGUMENT:
      return "an argument is out of range";
  }
  return "unknown status";
}
