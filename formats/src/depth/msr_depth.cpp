// MSR Action3D depth maps as MAT v5 files: which variable is the depth array, MATLAB's
// column-major rows x cols x frames to puppet's frame-major row-major layout, and the labels
// in the file name aAA_sSS_eEE (the same labels the skeleton importer gives its twin file).
#include <algorithm>
#include <array>
#include <cmath>

#include "core/files.h"
#include "datasets/datasets.h"
#include "datasets/import_helpers.h"
#include "depth/depth_maps.h"
#include "depth/mat_v5.h"

namespace puppet::formats {

namespace {

constexpr double kFps = 15;  // the dataset paper's capture rate

bool usable(const mat_v5::Variable& v) {
  return v.is_numeric() && !v.complex && !v.logical && (v.dims.size() == 2 || v.dims.size() == 3);
}

// The variable named `depth`, else the first named real numeric 2-D or 3-D array. An
// unnamed one is MATLAB's subsystem data, never a user's variable.
const mat_v5::Variable& choose(const std::vector<mat_v5::Variable>& vars, const std::string& file) {
  for (const auto& v : vars) {
    if (v.name != "depth") continue;
    if (!usable(v)) v.fail("variable " + v.describe() + " is not a 2-D or 3-D real numeric array");
    return v;
  }
  for (const auto& v : vars) {
    if (!v.name.empty() && usable(v)) return v;
  }
  std::string seen;
  for (const auto& v : vars) seen += (seen.empty() ? "" : ", ") + v.describe();
  throw FormatError(Location::at_byte(file, mat_v5::kHeaderBytes),
                    "no 2-D or 3-D real numeric array among the variables: " + seen);
}

void label(DepthSequence& d, const std::string& path) {
  const std::string name = datasets::file_name(path);
  std::vector<long long> n;
  if (!datasets::match_name(name, "a#_s#_e#_sdepth.mat", &n) &&
      !datasets::match_name(name, "a#_s#_e#_depth.mat", &n)) {
    d.metadata["labels"] = "none: the file name is not aAA_sSS_eEE_sdepth.mat";
    return;
  }
  d.metadata["class"] =
      datasets::class_name(datasets::kMsrAction3DActions, n[0], "action " + std::to_string(n[0]));
  d.metadata["action_id"] = std::to_string(n[0]);
  d.metadata["subject"] = std::to_string(n[1]);
  d.metadata["repetition"] = std::to_string(n[2]);
}

}  // namespace

bool looks_like_mat_v5(std::string_view head) {
  return mat_v5::looks_like_mat_v5(head);
}

DepthSequence parse_msr_depth_mat(std::string_view bytes, const std::string& file_for_errors) {
  const std::vector<mat_v5::Variable> vars = mat_v5::read_variables(bytes, file_for_errors);
  const mat_v5::Variable& v = choose(vars, file_for_errors);
  const std::size_t rows = v.dims[0], cols = v.dims[1];
  const std::size_t frames = v.dims.size() == 3 ? v.dims[2] : 1;
  if (v.count == 0) v.fail("variable " + v.describe() + " is empty");
  const std::vector<std::uint16_t> column_major = mat_v5::real_as_uint16(v);

  DepthSequence d;
  d.width = cols;
  d.height = rows;
  d.fps = kFps;
  d.values.resize(v.count);
  const std::size_t plane = rows * cols;  // <= count, which did not overflow
  for (std::size_t f = 0; f < frames; ++f) {
    for (std::size_t c = 0; c < cols; ++c) {
      const std::uint16_t* src = &column_major[f * plane + c * rows];
      std::uint16_t* dst = &d.values[f * plane + c];
      for (std::size_t r = 0; r < rows; ++r) dst[r * cols] = src[r];
    }
  }
  d.metadata["source"] = datasets::file_name(file_for_errors);
  d.metadata["dataset"] = dataset_name(Dataset::MsrAction3D);
  d.metadata["variable"] = v.name;
  d.metadata["units"] = "MSR depth counts (about 5 mm each, see SOURCES.md)";
  d.metadata["fps_nominal"] = "15";
  label(d, file_for_errors);
  return d;
}

DepthSequence read_msr_depth_mat(const std::string& path) {
  return parse_msr_depth_mat(read_file(path), path);
}

std::vector<std::uint16_t> msr_frame_mm(const DepthSequence& sequence, std::size_t frame,
                                        double mm_per_count) {
  const std::size_t n = sequence.width * sequence.height;
  std::vector<std::uint16_t> mm(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double z = sequence.values[frame * n + i] * mm_per_count;
    mm[i] = static_cast<std::uint16_t>(std::min(65535.0, std::round(z)));
  }
  return mm;
}

}  // namespace puppet::formats
