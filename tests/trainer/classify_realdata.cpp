#include "classify_realdata.h"

#include <algorithm>
#include <filesystem>

#include "inputs/inputs.h"
#include "skeleton/resample_frames.h"

namespace puppet::test {

namespace {

std::vector<std::string> files_in(const std::string& dir, const std::string& prefix,
                                  const std::string& suffix) {
  std::vector<std::string> out;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() >= prefix.size() + suffix.size() && name.rfind(prefix, 0) == 0 &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
      out.push_back(entry.path().string());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

int class_index(std::vector<std::string>& names, const std::string& name) {
  auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) {
    names.push_back(name);
    return static_cast<int>(names.size()) - 1;
  }
  return static_cast<int>(it - names.begin());
}

constexpr std::size_t kWarmupFrames = 60;  // 2 s at the model rate

}  // namespace

RealDataSet load_msr_action3d(const std::string& dir) {
  RealDataSet set;
  for (const std::string& file : files_in(dir, "a", "_skeleton3D.txt")) {
    formats::Recording r = trainer::resample_recording(formats::load_user_frames(file));
    trainer::LabelledSequence seq;
    seq.frames = std::move(r.frames);
    seq.label = class_index(set.class_names, r.metadata.at("class"));
    seq.subject = "msr-action3d:" + r.metadata.at("subject");
    seq.source = std::filesystem::path(file).filename().string();
    set.sequences.push_back(std::move(seq));
  }
  return set;
}

void add_utkinect(const std::string& dir, RealDataSet& into) {
  for (const std::string& file : files_in(dir, "joints_", ".txt")) {
    const formats::Recording r = trainer::resample_recording(formats::load_user_frames(file));
    for (const formats::Segment& segment : r.segments) {
      const std::size_t begin =
          segment.first_frame > kWarmupFrames ? segment.first_frame - kWarmupFrames : 0;
      trainer::LabelledSequence seq;
      seq.frames.assign(r.frames.begin() + static_cast<std::ptrdiff_t>(begin),
                        r.frames.begin() + static_cast<std::ptrdiff_t>(segment.last_frame) + 1);
      seq.label = class_index(into.class_names, segment.label);
      seq.frame_labels.assign(seq.frames.size(), seq.label);
      std::fill(seq.frame_labels.begin(),
                seq.frame_labels.begin() + static_cast<std::ptrdiff_t>(segment.first_frame - begin),
                -1);
      seq.subject = "utkinect:" + r.metadata.at("subject");
      seq.source = std::filesystem::path(file).filename().string() + "#" + segment.label;
      into.sequences.push_back(std::move(seq));
    }
  }
}

const std::vector<QuotedBaseline>& findings_baselines() {
  static const std::vector<QuotedBaseline> quoted = {
      {"findings: RBF SVM, pose only (w = 0)", 0.43, -1, 0.54},
      {"findings: RBF SVM, w = 5", 0.48, 0.53, 0.69},
      {"findings: RBF SVM, w = 15", 0.54, 0.69, 0.71},
      {"findings: linear SVM, w = 15", 0.40, 0.50, 0.48},
      {"findings: 1-nearest neighbour, w = 15", 0.55, 0.71, 0.77},
  };
  return quoted;
}

}  // namespace puppet::test
