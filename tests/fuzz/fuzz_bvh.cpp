#include <cstddef>
#include <cstdint>
#include <string_view>

#include "bvh/bvh.h"
#include "core/error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    auto file = puppet::formats::parse_bvh(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.bvh");
    file.skeleton.validate();
    (void)puppet::formats::to_character(file, "fuzz");
  } catch (const puppet::formats::FormatError&) {
  }
  return 0;
}
