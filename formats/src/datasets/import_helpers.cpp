#include "datasets/import_helpers.h"

#include <cctype>
#include <stdexcept>

#include "core/text.h"

namespace puppet::formats::datasets {

std::vector<Row> table_rows(std::string_view content, char delimiter) {
  std::vector<Row> rows;
  for (const TextLine& line : split_lines(content)) {
    if (trim(line.text).empty()) continue;
    Row row;
    row.line = line.number;
    row.fields = delimiter ? split_fields(line.text, delimiter) : split_whitespace(line.text);
    rows.push_back(std::move(row));
  }
  return rows;
}

std::vector<Row> frame_rows(const std::string& file, std::string_view content, char delimiter) {
  std::vector<Row> rows = table_rows(content, delimiter);
  if (rows.empty()) throw FormatError(Location::at_line(file, 1), "no frames: the file is empty");
  return rows;
}

Location at(const std::string& file, std::size_t line) {
  return Location::at_line(file, line);
}

void expect_fields(const std::string& file, const Row& row, std::size_t count, const char* what) {
  if (row.fields.size() != count) {
    throw FormatError(at(file, row.line), "expected " + std::to_string(count) + " " + what +
                                              " values, found " +
                                              std::to_string(row.fields.size()));
  }
}

Vec3 metres_at(const std::string& file, const Row& row, std::size_t first) {
  Vec3 p;
  for (int axis = 0; axis < 3; ++axis) {
    p[axis] = 1000.0 * parse_number(row.fields.at(first + static_cast<std::size_t>(axis)),
                                    at(file, row.line), "a joint coordinate (metres)", kMaxMetres);
  }
  return p;
}

TrackingState state_at(const std::string& file, const Row& row, std::size_t index) {
  return static_cast<TrackingState>(
      parse_integer(row.fields.at(index), at(file, row.line), "a tracking state", 0, 2));
}

long long timestamp_at(const std::string& file, const Row& row, std::size_t index,
                       const char* what) {
  return parse_integer(row.fields.at(index), at(file, row.line), what, 0, kMaxTimestamp);
}

void expect_increasing(const std::string& file, std::size_t line, long long previous,
                       long long value, bool allow_equal, const char* what) {
  if (value < previous || (!allow_equal && value == previous)) {
    throw FormatError(at(file, line), std::string(what) + " " + std::to_string(value) +
                                          (value == previous ? " repeats" : " goes back from ") +
                                          (value == previous ? "" : std::to_string(previous)));
  }
}

double RelativeClock::seconds(const std::string& file, const Row& row, std::size_t index,
                              const char* what) {
  long long t = timestamp_at(file, row, index, what);
  if (!started_) {
    started_ = true;
    first_ = t;
  } else {
    expect_increasing(file, row.line, previous_, t, false, what);
  }
  previous_ = t;
  return static_cast<double>(t - first_) * seconds_per_tick_;
}

UserFrame untracked_frame(std::size_t joints, double time_s) {
  UserFrame frame;
  frame.time_s = time_s;
  frame.position_mm.assign(joints, Vec3{});
  frame.state.assign(joints, TrackingState::NotTracked);
  return frame;
}

std::string file_name(const std::string& path) {
  std::size_t slash = path.find_last_of("/\\");
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

static bool same_letter(char a, char b) {
  return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
}

static bool is_digit(char c) {
  return c >= '0' && c <= '9';
}

// Backtracking over short patterns; captures are appended only on a whole match.
static bool match_from(std::string_view name, std::string_view pattern,
                       std::vector<std::string_view>& captures) {
  if (pattern.empty()) return name.empty();
  char p = pattern.front();
  if (p == '#' || p == '*') {
    for (std::size_t n = 1; n <= name.size(); ++n) {
      if (p == '#' && !is_digit(name[n - 1])) break;
      captures.push_back(name.substr(0, n));
      if (match_from(name.substr(n), pattern.substr(1), captures)) return true;
      captures.pop_back();
    }
    return false;
  }
  return !name.empty() && same_letter(name.front(), p) &&
         match_from(name.substr(1), pattern.substr(1), captures);
}

bool match_name(std::string_view name, std::string_view pattern, std::vector<long long>* numbers,
                std::vector<std::string>* words) {
  std::vector<std::string_view> captures;
  if (!match_from(name, pattern, captures)) return false;
  std::size_t k = 0;
  for (char p : pattern) {
    if (p != '#' && p != '*') continue;
    std::string_view c = captures[k++];
    if (p == '#' && numbers) {
      // Ids are a few digits; a longer run is not a dataset name.
      if (c.size() > 9) return false;
      numbers->push_back(std::stoll(std::string(c)));
    }
    if (p == '*' && words) words->emplace_back(c);
  }
  return true;
}

std::optional<std::vector<long long>> name_labels(Recording& recording, const std::string& path,
                                                  std::initializer_list<std::string_view> patterns,
                                                  const char* expected,
                                                  std::vector<std::string>* words) {
  const std::string name = file_name(path);
  for (std::string_view pattern : patterns) {
    std::vector<long long> numbers;
    if (words) words->clear();
    if (match_name(name, pattern, &numbers, words)) return numbers;
  }
  recording.metadata["labels"] = std::string("none: the file name is not ") + expected;
  return std::nullopt;
}

Recording start_recording(const JointSet& joints, Dataset dataset, const std::string& path,
                          int fps_nominal) {
  Recording r;
  r.joints = joints;
  r.metadata["source"] = file_name(path);
  r.metadata["dataset"] = dataset_name(dataset);
  r.metadata["fps_nominal"] = std::to_string(fps_nominal);
  r.metadata["units_original"] = "m";
  return r;
}

void label_clip(Recording& recording, const std::string& cls, long long action_id,
                long long subject, long long repetition) {
  recording.metadata["class"] = cls;
  recording.metadata["action_id"] = std::to_string(action_id);
  if (subject >= 0) recording.metadata["subject"] = std::to_string(subject);
  if (repetition >= 0) recording.metadata["repetition"] = std::to_string(repetition);
  if (!recording.frames.empty()) {
    recording.segments.push_back({cls, 0, recording.frames.size() - 1});
  }
}

Recording finish(Recording recording, const std::string& path) {
  try {
    recording.validate();
  } catch (const std::invalid_argument& e) {
    throw FormatError(Location::whole(path),
                      std::string("imported recording is invalid: ") + e.what());
  }
  return recording;
}

}  // namespace puppet::formats::datasets
