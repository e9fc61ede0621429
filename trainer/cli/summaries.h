// Human-readable and JSON summaries of what the readers deliver; `inspect` prints them and
// the training report reuses them.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "depth/depth_maps.h"
#include "model/motion.h"
#include "model/recording.h"
#include "project/project.h"

namespace puppet::trainer::cli {

nlohmann::json character_summary_json(const formats::Character& character);
std::string character_summary_text(const formats::Character& character);
nlohmann::json recording_summary_json(const formats::Recording& recording);
std::string recording_summary_text(const formats::Recording& recording);
nlohmann::json depth_summary_json(const formats::DepthSequence& depth);
std::string depth_summary_text(const formats::DepthSequence& depth);
// A dataset's plain-text list of labels or sequence names.
nlohmann::json label_list_summary_json(const std::string& content);
std::string label_list_summary_text(const std::string& content);
nlohmann::json project_summary_json(const formats::Project& project);
std::string project_summary_text(const formats::Project& project);

}  // namespace puppet::trainer::cli
