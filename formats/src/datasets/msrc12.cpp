// MSRC-12: rows "time x0 y0 z0 w0 ... x19 y19 z19 w19" (microseconds, Kinect v1 order,
// metres, w = 1 when the joint is valid), 30 fps; the gesture and person in the file name.
#include <array>

#include "core/text.h"
#include "datasets/import_helpers.h"
#include "datasets/importers.h"
#include "model/joint_sets.h"

namespace puppet::formats::datasets {

namespace {

constexpr std::size_t kJoints = 20;
constexpr int kFps = 30;

// Gesture 1 is confirmed by SOURCES.md for the files here; 2-12 follow the MSRC-12
// description document's numbering.
constexpr std::array<const char*, 12> kGestures = {"Start system / lift outstretched arms",
                                                   "Duck / crouch",
                                                   "Push right",
                                                   "Goggles",
                                                   "Wind it up",
                                                   "Shoot",
                                                   "Bow",
                                                   "Throw",
                                                   "Had enough",
                                                   "Change weapon",
                                                   "Beat both",
                                                   "Kick"};

void label_from_name(Recording& r, const std::string& path) {
  auto n =
      name_labels(r, path, {"P#_#_#_p#.csv", "P#_#_#A_p#.csv"}, "P<a>_<b>_<gesture>_p<person>.csv");
  if (!n) return;
  const long long gesture = (*n)[2];
  const std::string name = file_name(path);
  r.metadata["msrc12_sequence"] = name.substr(0, name.rfind("_p"));
  label_clip(r, class_name(kGestures, gesture, "gesture " + std::to_string(gesture)), gesture,
             (*n)[3]);
}

}  // namespace

Recording read_msrc12(const std::string& path, std::string_view content) {
  Recording r = start_recording(kinect_v1(), Dataset::Msrc12, path, kFps);
  RelativeClock clock(1e-6);
  std::size_t untracked = 0;
  for (const Row& row : frame_rows(path, content, '\0')) {
    expect_fields(path, row, 1 + 4 * kJoints, "'time + 20 x y z w'");
    UserFrame frame =
        untracked_frame(kJoints, clock.seconds(path, row, 0, "a time (microseconds)"));
    bool any = false;
    for (std::size_t j = 0; j < kJoints; ++j) {
      frame.position_mm[j] = metres_at(path, row, 1 + 4 * j);
      double w = parse_number(row.fields[4 + 4 * j], at(path, row.line), "a joint validity w");
      // Leading rows before tracking starts are all zeros with w = 0: they stay as frames
      // with every joint NotTracked, so the timeline keeps its real start.
      frame.state[j] = w == 1.0 ? TrackingState::Tracked : TrackingState::NotTracked;
      any = any || w == 1.0;
    }
    if (!any) ++untracked;
    r.frames.push_back(std::move(frame));
  }
  r.metadata["frames_without_user"] = std::to_string(untracked);
  label_from_name(r, path);
  return finish(std::move(r), path);
}

}  // namespace puppet::formats::datasets
