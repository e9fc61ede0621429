#include "core/error.h"

namespace puppet::formats {

std::string Location::to_string() const {
  if (line > 0) return file + ":" + std::to_string(line);
  if (has_byte) return file + ": byte " + std::to_string(byte);
  return file;
}

FormatError::FormatError(Location where, const std::string& reason)
    : std::runtime_error(where.to_string() + ": " + reason),
      where_(std::move(where)),
      reason_(reason) {}

}  // namespace puppet::formats
