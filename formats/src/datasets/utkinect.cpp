// UTKinect-Action3D: rows "frameNumber x0 y0 z0 ... x19 y19 z19" (Kinect v1 order, metres),
// frame numbers of the 30 fps video; segment labels in actionLabel.txt next to the file.
#include <filesystem>
#include <map>
#include <utility>

#include "core/files.h"
#include "core/text.h"
#include "datasets/import_helpers.h"
#include "datasets/importers.h"
#include "model/joint_sets.h"

namespace puppet::formats::datasets {

namespace {

constexpr std::size_t kJoints = 20;
constexpr int kFps = 30;

struct LabelEntry {
  std::string label;
  bool missing = false;  // "NaN NaN" upstream: the action has no frames
  long long start = 0;
  long long end = 0;
};

using SequenceKey = std::pair<long long, long long>;  // subject, execution

long long label_frame(const std::string& file, const Row& row, std::size_t i, bool& missing) {
  std::string_view t = row.fields[i];
  if (match_name(t, "nan", nullptr)) {
    missing = true;
    return 0;
  }
  return timestamp_at(file, row, i, "a label frame number");
}

// Blocks "sSS_eEE" followed by lines "label: start end". The whole file is checked, so a
// damaged label file is reported even when the damage is in another sequence's block.
std::map<SequenceKey, std::vector<LabelEntry>> parse_labels(const LabelFile& file) {
  std::map<SequenceKey, std::vector<LabelEntry>> blocks;
  std::map<SequenceKey, std::size_t> header_line;
  std::vector<LabelEntry>* current = nullptr;
  for (const Row& row : table_rows(file.content, '\0')) {
    std::vector<long long> n;
    if (row.fields.size() == 1 && match_name(row.fields[0], "s#_e#", &n)) {
      SequenceKey key{n[0], n[1]};
      auto [it, fresh] = header_line.emplace(key, row.line);
      if (!fresh) {
        throw FormatError(at(file.path, row.line), "block " + std::string(row.fields[0]) +
                                                       " repeats (first at line " +
                                                       std::to_string(it->second) + ")");
      }
      current = &blocks[key];
      continue;
    }
    if (!current) {
      throw FormatError(at(file.path, row.line), "expected a block header 'sSS_eEE'");
    }
    if (row.fields.size() != 3 || row.fields[0].size() < 2 || row.fields[0].back() != ':') {
      throw FormatError(at(file.path, row.line), "expected 'label: startFrame endFrame'");
    }
    LabelEntry e;
    e.label = std::string(row.fields[0].substr(0, row.fields[0].size() - 1));
    e.start = label_frame(file.path, row, 1, e.missing);
    e.end = label_frame(file.path, row, 2, e.missing);
    if (!e.missing && e.start > e.end) {
      throw FormatError(at(file.path, row.line), "label '" + e.label + "' ends before it starts");
    }
    current->push_back(std::move(e));
  }
  return blocks;
}

// Frame numbers -> recording frames: the first frame numbered >= start to the last <= end.
void add_segments(Recording& r, const std::vector<long long>& numbers,
                  const std::vector<LabelEntry>& entries) {
  std::string skipped;
  for (const LabelEntry& e : entries) {
    std::size_t first = 0;
    while (first < numbers.size() && numbers[first] < e.start) ++first;
    std::size_t end = first;
    while (end < numbers.size() && numbers[end] <= e.end) ++end;
    if (e.missing || end == first) {
      skipped += (skipped.empty() ? "" : ", ") + e.label + (e.missing ? " (NaN)" : " (no rows)");
      continue;
    }
    r.segments.push_back({e.label, first, end - 1});
  }
  if (!skipped.empty()) r.metadata["labels_skipped"] = skipped;
}

void label(Recording& r, const std::string& path, const std::vector<long long>& numbers,
           const std::optional<LabelFile>& labels) {
  auto name = name_labels(r, path, {"joints_s#_e#.txt"}, "joints_sSS_eEE.txt");
  if (!name) return;
  const std::vector<long long>& n = *name;
  r.metadata["subject"] = std::to_string(n[0]);
  r.metadata["repetition"] = std::to_string(n[1]);
  if (!labels) {
    r.metadata["labels"] = "none: no actionLabel.txt next to the file";
    return;
  }
  auto blocks = parse_labels(*labels);
  auto it = blocks.find({n[0], n[1]});
  if (it == blocks.end()) {
    r.metadata["labels"] = "none: " + file_name(labels->path) + " has no block for this sequence";
    return;
  }
  r.metadata["labels"] = file_name(labels->path);
  add_segments(r, numbers, it->second);
}

}  // namespace

std::optional<LabelFile> find_utkinect_labels(const std::string& path) {
  std::filesystem::path p = std::filesystem::path(path).parent_path() / "actionLabel.txt";
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) return std::nullopt;
  return LabelFile{p.string(), read_file(p.string())};
}

Recording read_utkinect(const std::string& path, std::string_view content,
                        const std::optional<LabelFile>& labels) {
  Recording r = start_recording(kinect_v1(), Dataset::UTKinect, path, kFps);
  std::vector<long long> numbers;  // frame number of each recording frame
  std::size_t duplicates = 0;
  for (const Row& row : frame_rows(path, content, '\0')) {
    expect_fields(path, row, 1 + 3 * kJoints, "'frameNumber + 20 x y z'");
    long long number = timestamp_at(path, row, 0, "a frame number");
    UserFrame frame = untracked_frame(kJoints, static_cast<double>(number) / kFps);
    for (std::size_t j = 0; j < kJoints; ++j) {
      Vec3 p = metres_at(path, row, 1 + 3 * j);
      frame.position_mm[j] = p;
      frame.state[j] = p == Vec3{} ? TrackingState::NotTracked : TrackingState::Tracked;
    }
    if (!numbers.empty()) {
      expect_increasing(path, row.line, numbers.back(), number, true, "frame number");
      // ~2% of UTKinect frames carry a second, slightly different skeleton: keep the first.
      if (number == numbers.back()) {
        ++duplicates;
        continue;
      }
    }
    numbers.push_back(number);
    r.frames.push_back(std::move(frame));
  }
  r.metadata["duplicates_dropped"] = std::to_string(duplicates);
  label(r, path, numbers, labels);
  return finish(std::move(r), path);
}

}  // namespace puppet::formats::datasets
