// Depth-map sequences and the MSR Action3D depth importer (MATLAB MAT v5 files, see
// docs/formats/depth-maps.md). A reader only: the format is a public dataset's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace puppet::formats {

// MSR Action3D's depth maps count about 5 mm per unit, not millimetres: measured against the
// reference skeletons (the heads' and hands' joints lie a few cm behind the surface at that
// scale; docs/tracker.md, "Real depth"). Every reader of those maps as millimetres uses it.
constexpr double kMsrMillimetresPerCount = 5.0;

struct DepthSequence {
  std::size_t width = 0, height = 0;
  // Frame-major, row-major within a frame (row 0 the top):
  // values[f * width * height + row * width + col]. 0 is background.
  std::vector<std::uint16_t> values;
  std::size_t frame_count() const {
    return width * height == 0 ? 0 : values.size() / (width * height);
  }
  // "source", "dataset", "variable", "units", "fps_nominal", and from an MSR name
  // aAA_sSS_eEE: "class", "action_id", "subject", "repetition" (else "labels" says why not).
  std::map<std::string, std::string> metadata;
  double fps = 15;
};

// Frame `frame` of an MSR sequence in millimetres (value * mm_per_count, rounded, capped at
// 65535); 0 stays 0 (background).
std::vector<std::uint16_t> msr_frame_mm(const DepthSequence& sequence, std::size_t frame,
                                        double mm_per_count = kMsrMillimetresPerCount);

// Parses a level-5 MAT-file: the 3-D or 2-D numeric array named `depth`, else the first
// named 2-D or 3-D real numeric array, as rows x cols (x frames), column-major. Throws
// FormatError (with the byte offset) on anything malformed or unsupported.
DepthSequence parse_msr_depth_mat(std::string_view bytes, const std::string& file_for_errors);
DepthSequence read_msr_depth_mat(const std::string& path);

// The 128-byte header's text ("MATLAB 5.0 MAT-file"), version 0x0100 and 'IM'/'MI'.
bool looks_like_mat_v5(std::string_view head);

}  // namespace puppet::formats
