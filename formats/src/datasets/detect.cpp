// Which dataset a file belongs to, and the one entry point that imports any of them.
#include <charconv>

#include "core/files.h"
#include "core/text.h"
#include "datasets/datasets.h"
#include "datasets/import_helpers.h"
#include "datasets/importers.h"

namespace puppet::formats {

namespace {

using datasets::match_name;

std::optional<Dataset> by_name(const std::string& path) {
  const std::string name = datasets::file_name(path);
  if (match_name(name, "a#_s#_e#_skeleton3D.txt", nullptr)) return Dataset::MsrAction3D;
  if (match_name(name, "joints_s#_e#.txt", nullptr)) return Dataset::UTKinect;
  if (match_name(name, "P#_#_#_p#.csv", nullptr) || match_name(name, "P#_#_#A_p#.csv", nullptr)) {
    return Dataset::Msrc12;
  }
  if (match_name(name, "Ges#_*.csv", nullptr) ||
      match_name(name, "KinectReader_joints.csv", nullptr)) {
    return Dataset::KinectV2Labanotation;
  }
  if (match_name(name, "S#C#P#R#A#.skeleton", nullptr)) return Dataset::NtuRgbd;
  return std::nullopt;
}

// The first record's shape: the five formats differ in delimiter and column count, so one
// line tells them apart. Only the head of the file is scanned. `strong` marks the wide rows
// (61, 81, 101 values) that no damage or other format produces by accident; one or four
// values on a line are a weaker hint.
struct Shape {
  Dataset dataset;
  bool strong;
};

// A weak shape (one or four values) counts only when the values are numbers, so a list of
// names (a dataset's label file) is not taken for frames.
bool all_numbers(const std::vector<std::string_view>& tokens) {
  for (std::string_view t : tokens) {
    double v = 0;
    if (!t.empty() && t.front() == '+') t.remove_prefix(1);
    auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (t.empty() || r.ec != std::errc() || r.ptr != t.data() + t.size()) return false;
  }
  return true;
}

std::optional<Shape> by_shape(std::string_view content) {
  constexpr std::size_t kHead = 4096;
  for (const TextLine& line : split_lines(content.substr(0, kHead))) {
    if (trim(line.text).empty()) continue;
    if (line.text.find(',') != std::string_view::npos) {
      std::size_t n = split_fields(line.text, ',').size();
      if (n == 101 || n == 102) return Shape{Dataset::KinectV2Labanotation, true};
      return std::nullopt;
    }
    const std::vector<std::string_view> tokens = split_whitespace(line.text);
    switch (tokens.size()) {
      case 1:
        if (!all_numbers(tokens)) return std::nullopt;
        return Shape{Dataset::NtuRgbd, false};
      case 4:
        if (!all_numbers(tokens)) return std::nullopt;
        return Shape{Dataset::MsrAction3D, false};
      case 61:
        return Shape{Dataset::UTKinect, true};
      case 81:
        return Shape{Dataset::Msrc12, true};
      default:
        return std::nullopt;
    }
  }
  return std::nullopt;
}

}  // namespace

const char* dataset_name(Dataset dataset) {
  switch (dataset) {
    case Dataset::MsrAction3D:
      return "MSR Action3D";
    case Dataset::UTKinect:
      return "UTKinect-Action3D";
    case Dataset::Msrc12:
      return "MSRC-12";
    case Dataset::KinectV2Labanotation:
      return "Kinect v2 LabanotationSuite";
    case Dataset::NtuRgbd:
      return "NTU RGB+D";
  }
  return "unknown";
}

std::optional<Dataset> detect_dataset(const std::string& path, std::string_view content) {
  // A dataset's own file name decides, so a damaged file is reported by its own importer
  // with the line at fault; a strong shape of another dataset overrides a misleading name,
  // and the shape alone recognises a renamed file.
  std::optional<Dataset> name = by_name(path);
  std::optional<Shape> shape = by_shape(content);
  if (name && !(shape && shape->strong)) return name;
  if (shape) return shape->dataset;
  return std::nullopt;
}

Recording import_dataset_content(const std::string& path, std::string_view content,
                                 const DatasetOptions& options) {
  std::optional<Dataset> dataset = options.force ? options.force : detect_dataset(path, content);
  if (!dataset) {
    throw FormatError(Location::whole(path),
                      "not a known Kinect dataset file (neither its name nor its first line "
                      "matches MSR Action3D, UTKinect, MSRC-12, Kinect v2 Labanotation or NTU "
                      "RGB+D)");
  }
  switch (*dataset) {
    case Dataset::MsrAction3D:
      return datasets::read_msr_action3d(path, content);
    case Dataset::UTKinect:
      return datasets::read_utkinect(path, content, datasets::find_utkinect_labels(path));
    case Dataset::Msrc12:
      return datasets::read_msrc12(path, content);
    case Dataset::KinectV2Labanotation:
      return datasets::read_labanotation(path, content);
    case Dataset::NtuRgbd:
      return datasets::read_ntu_rgbd(path, content, options.ntu_body);
  }
  throw FormatError(Location::whole(path), "unknown dataset");
}

Recording import_dataset(const std::string& path, const DatasetOptions& options) {
  std::string content = read_file(path);
  return import_dataset_content(path, content, options);
}

}  // namespace puppet::formats
