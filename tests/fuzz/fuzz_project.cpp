#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.h"
#include "project/project.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    auto p = puppet::formats::parse_project(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.toml", "/tmp");
    (void)puppet::formats::format_project(p);
  } catch (const puppet::formats::FormatError&) {
  }
  return 0;
}
