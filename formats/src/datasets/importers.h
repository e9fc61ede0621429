// One reader per dataset, on content in memory (datasets.h dispatches to them). Internal to
// formats/src/datasets and its tests.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "model/recording.h"

namespace puppet::formats::datasets {

Recording read_msr_action3d(const std::string& path, std::string_view content);

// UTKinect's segment labels live in a separate actionLabel.txt; nullopt when it is absent.
struct LabelFile {
  std::string path;
  std::string content;
};
Recording read_utkinect(const std::string& path, std::string_view content,
                        const std::optional<LabelFile>& labels);
// actionLabel.txt next to `path`, when there is one.
std::optional<LabelFile> find_utkinect_labels(const std::string& path);

Recording read_msrc12(const std::string& path, std::string_view content);
Recording read_labanotation(const std::string& path, std::string_view content);
Recording read_ntu_rgbd(const std::string& path, std::string_view content, int body);

}  // namespace puppet::formats::datasets
