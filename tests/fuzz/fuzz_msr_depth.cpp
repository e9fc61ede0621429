// MSR Action3D depth maps (formats/src/depth/, docs/formats/depth-maps.md): MATLAB MAT v5
// files, compressed or not, as the live loop's --simulate and the trainer read them; then
// its frames in millimetres, as the tracker is fed them.
//
// Beyond the sanitizers: a refusal is a FormatError naming the file and a byte offset inside
// it; a sequence read has whole frames of a non-empty size.
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/error.h"
#include "depth/depth_maps.h"

namespace {

void require(bool ok) {
  if (!ok) std::abort();
}

const std::string kName = "a01_s01_e01_sdepth.mat";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  try {
    const puppet::formats::DepthSequence s = puppet::formats::parse_msr_depth_mat(bytes, kName);
    require(s.width > 0 && s.height > 0 && s.frame_count() > 0);
    require(s.values.size() == s.frame_count() * s.width * s.height);
    require(s.metadata.count("source") == 1);
    // The first and the last frame: the same code for each, and a real file has dozens.
    for (std::size_t f : {std::size_t{0}, s.frame_count() - 1}) {
      require(puppet::formats::msr_frame_mm(s, f).size() == s.width * s.height);
    }
  } catch (const puppet::formats::FormatError& e) {
    require(e.where().file == kName && e.where().has_byte && e.where().byte <= size);
  }
  return 0;
}
