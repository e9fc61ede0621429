// The first byte picks which dataset reader gets the rest, so each is reached directly.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/error.h"
#include "datasets/datasets.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using puppet::formats::Dataset;
  if (size == 0) return 0;
  static const Dataset kinds[] = {Dataset::MsrAction3D, Dataset::UTKinect, Dataset::Msrc12,
                                  Dataset::KinectV2Labanotation, Dataset::NtuRgbd};
  static const char* names[] = {"a01_s01_e01_skeleton3D.txt", "joints_s01_e01.txt",
                                "P1_1_1_p06.csv", "Ges01_wavehand.csv",
                                "S001C001P001R001A001.skeleton"};
  const int k = data[0] % 5;
  puppet::formats::DatasetOptions options;
  options.force = kinds[k];
  try {
    auto r = puppet::formats::import_dataset_content(
        names[k], std::string_view(reinterpret_cast<const char*>(data + 1), size - 1), options);
    r.validate();
  } catch (const puppet::formats::FormatError&) {
  }
  return 0;
}
