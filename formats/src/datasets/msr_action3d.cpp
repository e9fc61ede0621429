// MSR Action3D skeletons ("real world coordinates" release): 20 lines "x y z c" per frame,
// joints in MSR's own order, metres, 15 fps, labels in the file name aAA_sSS_eEE.
#include <array>

#include "core/text.h"
#include "datasets/import_helpers.h"
#include "datasets/importers.h"
#include "model/joint_sets.h"

namespace puppet::formats::datasets {

namespace {

constexpr std::size_t kJoints = 20;
constexpr int kFps = 15;

// MSR line k of a frame holds Kinect v1 joint kFromMsr[k] (order from the dataset's
// body_model.mat, see SOURCES.md).
constexpr std::array<int, kJoints> kFromMsr = {
    kv1::ShoulderLeft, kv1::ShoulderRight, kv1::ShoulderCenter, kv1::Spine,      kv1::HipLeft,
    kv1::HipRight,     kv1::HipCenter,     kv1::ElbowLeft,      kv1::ElbowRight, kv1::WristLeft,
    kv1::WristRight,   kv1::HandLeft,      kv1::HandRight,      kv1::KneeLeft,   kv1::KneeRight,
    kv1::AnkleLeft,    kv1::AnkleRight,    kv1::FootLeft,       kv1::FootRight,  kv1::Head};

// A confidence of 0 still comes with a plausible position (the tracker derives HipCenter,
// Spine and ShoulderCenter from their neighbours), which is what Inferred means; only a
// joint at the exact origin carries no position at all.
TrackingState state_of(double confidence, const Vec3& p) {
  if (p == Vec3{}) return TrackingState::NotTracked;
  return confidence >= 0.5 ? TrackingState::Tracked : TrackingState::Inferred;
}

void label_from_name(Recording& r, const std::string& path) {
  auto n = name_labels(r, path, {"a#_s#_e#_skeleton3D.txt"}, "aAA_sSS_eEE_skeleton3D.txt");
  if (!n) return;
  const long long action = (*n)[0];
  label_clip(r,
             class_name(datasets::kMsrAction3DActions, action, "action " + std::to_string(action)),
             action, (*n)[1], (*n)[2]);
}

}  // namespace

Recording read_msr_action3d(const std::string& path, std::string_view content) {
  Recording r = start_recording(kinect_v1(), Dataset::MsrAction3D, path, kFps);
  std::vector<Row> rows = frame_rows(path, content, '\0');
  if (rows.size() % kJoints != 0) {
    throw FormatError(at(path, rows.back().line),
                      "file ends inside frame " + std::to_string(rows.size() / kJoints) + ": " +
                          std::to_string(rows.size() % kJoints) + " of " + std::to_string(kJoints) +
                          " joint lines");
  }
  for (std::size_t first = 0; first < rows.size(); first += kJoints) {
    UserFrame frame = untracked_frame(kJoints, static_cast<double>(first / kJoints) / kFps);
    for (std::size_t k = 0; k < kJoints; ++k) {
      const Row& row = rows[first + k];
      expect_fields(path, row, 4, "'x y z c'");
      Vec3 p = metres_at(path, row, 0);
      double c = parse_number(row.fields[3], at(path, row.line), "a confidence", 1.0);
      if (c < 0) throw FormatError(at(path, row.line), "confidence must lie in [0, 1]");
      auto j = static_cast<std::size_t>(kFromMsr[k]);
      frame.position_mm[j] = p;
      frame.state[j] = state_of(c, p);
    }
    r.frames.push_back(std::move(frame));
  }
  label_from_name(r, path);
  return finish(std::move(r), path);
}

}  // namespace puppet::formats::datasets
