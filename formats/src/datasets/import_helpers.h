// What the dataset importers share: row splitting with column checks, metres to millimetres,
// tracking states, file-name label patterns and the common metadata. One place, so the five
// importers differ only in what their formats really differ in.
#pragma once

#include <array>
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/error.h"
#include "datasets/datasets.h"
#include "model/recording.h"

namespace puppet::formats::datasets {

// No Kinect reports a joint farther than a few metres; anything beyond this is damage.
constexpr double kMaxMetres = 100.0;
// Timestamps (microseconds, 100-ns ticks) and frame numbers are integers; this is about
// 28 years in 100-ns ticks and leaves room for subtraction without overflow.
constexpr long long kMaxTimestamp = 1LL << 53;

// One non-blank line of a table, split into fields.
struct Row {
  std::vector<std::string_view> fields;
  std::size_t line = 0;
};

// The non-blank lines of `content`, split on runs of blanks (delimiter '\0') or on one
// delimiter character (CSV).
std::vector<Row> table_rows(std::string_view content, char delimiter);
// The same, throwing "no frames" when there is no row at all: every table format here has
// one frame (or joint) per row.
std::vector<Row> frame_rows(const std::string& file, std::string_view content, char delimiter);

// Throws "expected N <what> values, found M" at the row's line unless the row has exactly
// `count` fields.
void expect_fields(const std::string& file, const Row& row, std::size_t count, const char* what);

Location at(const std::string& file, std::size_t line);

// Three consecutive fields from `first` as a position in millimetres.
Vec3 metres_at(const std::string& file, const Row& row, std::size_t first);
// A Kinect trackingState field: 0 NotTracked, 1 Inferred, 2 Tracked.
TrackingState state_at(const std::string& file, const Row& row, std::size_t index);
long long timestamp_at(const std::string& file, const Row& row, std::size_t index,
                       const char* what);
// Throws at `line` unless `value` is greater than `previous` (or at least, when
// `allow_equal`): a dataset's time or frame number never goes backwards.
void expect_increasing(const std::string& file, std::size_t line, long long previous,
                       long long value, bool allow_equal, const char* what);

// Time of each row from an integer timestamp column, in seconds from the first row; each
// timestamp must be later than the one before (MSRC-12, Labanotation).
class RelativeClock {
 public:
  explicit RelativeClock(double seconds_per_tick) : seconds_per_tick_(seconds_per_tick) {}
  double seconds(const std::string& file, const Row& row, std::size_t index, const char* what);

 private:
  double seconds_per_tick_;
  bool started_ = false;
  long long first_ = 0;
  long long previous_ = 0;
};

// A frame of `joints` joints at the origin, all NotTracked (no user in view).
UserFrame untracked_frame(std::size_t joints, double time_s);

// The file's name without its folder.
std::string file_name(const std::string& path);

// Matches a file name against a pattern: '#' takes one or more digits (returned in
// `numbers`), '*' one or more characters (returned in `words`); letters compare without case.
bool match_name(std::string_view name, std::string_view pattern, std::vector<long long>* numbers,
                std::vector<std::string>* words = nullptr);

// The numbers in the file's name when it matches one of `patterns` (see match_name).
// Otherwise sets "labels" to say the name (a renamed file) carries none, and returns nullopt.
std::optional<std::vector<long long>> name_labels(Recording& recording, const std::string& path,
                                                  std::initializer_list<std::string_view> patterns,
                                                  const char* expected,
                                                  std::vector<std::string>* words = nullptr);

// A new recording with the metadata every importer sets.
Recording start_recording(const JointSet& joints, Dataset dataset, const std::string& path,
                          int fps_nominal);

// A class name from a dataset's table of ids 1..N; `fallback` for an id outside it.
// MSR Action3D's 20 actions, ids 1..20 (the dataset paper's list); both the skeleton and
// the depth-map importers label clips with it.
inline constexpr std::array<const char*, 20> kMsrAction3DActions = {
    "high arm wave", "horizontal arm wave", "hammer",        "hand catch",
    "forward punch", "high throw",          "draw x",        "draw tick",
    "draw circle",   "hand clap",           "two hand wave", "side-boxing",
    "bend",          "forward kick",        "side kick",     "jogging",
    "tennis swing",  "tennis serve",        "golf swing",    "pick up & throw"};

template <std::size_t N>
std::string class_name(const std::array<const char*, N>& names, long long id,
                       const std::string& fallback) {
  return id >= 1 && id <= static_cast<long long>(N) ? names[static_cast<std::size_t>(id - 1)]
                                                    : fallback;
}

// A clip of one class: sets "class", "action_id", "subject" and "repetition" (the last two
// only when >= 0) and one segment over every frame labelled with the class.
void label_clip(Recording& recording, const std::string& cls, long long action_id,
                long long subject = -1, long long repetition = -1);

// Runs Recording::validate(); an importer bug would surface as a FormatError on the file.
Recording finish(Recording recording, const std::string& path);

}  // namespace puppet::formats::datasets
