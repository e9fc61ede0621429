// Microsoft LabanotationSuite Kinect v2 captures (GesNN_name.csv, KinectReader joints.csv):
// CSV rows "timestamp, 25 x (X, Y, Z, trackingState)," with 100-ns ticks, metres.
#include <array>

#include "core/text.h"
#include "datasets/import_helpers.h"
#include "datasets/importers.h"
#include "model/joint_sets.h"

namespace puppet::formats::datasets {

namespace {

constexpr std::size_t kJoints = 25;
constexpr std::size_t kValues = 1 + 4 * kJoints;
constexpr int kFps = 30;

// The six gestures of LabanEditor's data_input folder, as SOURCES.md describes them.
constexpr std::array<const char*, 6> kGestures = {"wave hand",           "balancing hands",
                                                  "draw lines",          "come here",
                                                  "demonstrative point", "chicken wing"};

void label_from_name(Recording& r, const std::string& path) {
  std::vector<std::string> words;
  auto n = name_labels(r, path, {"Ges#_*.csv"}, "GesNN_name.csv", &words);
  if (!n) return;
  label_clip(r, class_name(kGestures, (*n)[0], words[0]), (*n)[0]);
}

}  // namespace

Recording read_labanotation(const std::string& path, std::string_view content) {
  Recording r = start_recording(kinect_v2(), Dataset::KinectV2Labanotation, path, kFps);
  RelativeClock clock(1e-7);
  for (Row row : frame_rows(path, content, ',')) {
    // KinectReader ends every row with a comma; a row without it is accepted too.
    if (row.fields.size() == kValues + 1 && row.fields.back().empty()) row.fields.pop_back();
    expect_fields(path, row, kValues, "'timestamp + 25 X,Y,Z,trackingState'");
    UserFrame frame = untracked_frame(kJoints, clock.seconds(path, row, 0, "a timestamp (100 ns)"));
    for (std::size_t j = 0; j < kJoints; ++j) {
      frame.position_mm[j] = metres_at(path, row, 1 + 4 * j);
      frame.state[j] = state_at(path, row, 4 + 4 * j);
    }
    r.frames.push_back(std::move(frame));
  }
  label_from_name(r, path);
  return finish(std::move(r), path);
}

}  // namespace puppet::formats::datasets
