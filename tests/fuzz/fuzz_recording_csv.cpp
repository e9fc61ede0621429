#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.h"
#include "recording/recording_csv.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    auto r = puppet::formats::parse_recording_csv(
        std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.csv");
    r.validate();
  } catch (const puppet::formats::FormatError&) {
  }
  return 0;
}
