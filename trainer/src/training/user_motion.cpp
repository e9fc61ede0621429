#include "training/user_motion.h"

#include <stdexcept>

#include "inputs/inputs.h"
#include "model/joint_sets.h"
#include "project/joint_map.h"
#include "skeleton/user_frames_from_motion.h"

namespace puppet::trainer {

namespace {

formats::Recording mocap_as_kinect(const std::string& path, const std::string& clip,
                                   const formats::Project& project) {
  formats::CharacterOptions load;
  load.scale_to_mm = project.user.scale_to_mm;
  const formats::Character mocap =
      formats::load_character(clip.empty() ? path : path + "#" + clip, load);
  if (mocap.clips.empty()) throw std::invalid_argument(path + ": the file has no motion");
  formats::JointNameMap map;
  if (project.user.joint_map) {
    map = formats::read_joint_map(project.user.joint_map->resolved);
  } else if (auto guessed = guess_kinect_v1_map(mocap.skeleton)) {
    map = *guessed;
  } else {
    throw std::invalid_argument(path +
                                ": the skeleton's joint names are neither the CMU nor the Bandai "
                                "Namco naming; give [user] joint_map");
  }
  formats::Recording r = user_frames_from_motion(mocap.skeleton, mocap.clips.front(), map);
  r.metadata["source"] = clip.empty() ? path : path + "#" + clip;
  return r;
}

}  // namespace

formats::Recording load_user_motion(const std::string& path, const std::string& clip,
                                    const formats::Project& project) {
  const formats::InputKind kind = formats::detect_input(path);
  if (formats::is_character(kind)) return mocap_as_kinect(path, clip, project);
  if (!formats::is_user_frames(kind)) {
    throw std::invalid_argument(path + ": not user motion (a " + formats::input_kind_name(kind) +
                                "); give a recording, a dataset file or a mocap file#clip");
  }
  if (!clip.empty()) {
    throw std::invalid_argument(path + "#" + clip +
                                ": a recording holds one motion; name segments with `segment`");
  }
  return to_kinect_v1(formats::load_user_frames(path));
}

formats::Recording to_kinect_v1(const formats::Recording& recording) {
  const formats::JointSet& v1 = formats::kinect_v1();
  if (recording.joints.name == v1.name) return recording;
  if (recording.joints.name != formats::kinect_v2().name) {
    throw std::invalid_argument("joint set '" + recording.joints.name +
                                "' is neither kinect-v1 nor kinect-v2");
  }
  // v1 joint -> v2 joint: the same names, but for the three spine joints.
  int from[formats::kv1::Count];
  for (int j = 0; j < formats::kv1::Count; ++j) from[j] = j;
  from[formats::kv1::HipCenter] = formats::kv2::SpineBase;
  from[formats::kv1::Spine] = formats::kv2::SpineMid;
  from[formats::kv1::ShoulderCenter] = formats::kv2::SpineShoulder;
  formats::Recording out;
  out.joints = v1;
  out.metadata = recording.metadata;
  out.metadata["reduced_from"] = recording.joints.name;
  out.segments = recording.segments;
  out.frames.reserve(recording.frames.size());
  for (const formats::UserFrame& f : recording.frames) {
    formats::UserFrame g;
    g.time_s = f.time_s;
    for (int j = 0; j < formats::kv1::Count; ++j) {
      g.position_mm.push_back(f.position_mm[static_cast<std::size_t>(from[j])]);
      g.state.push_back(f.state[static_cast<std::size_t>(from[j])]);
    }
    out.frames.push_back(std::move(g));
  }
  return out;
}

formats::Recording cut_frames(const formats::Recording& recording, std::size_t first,
                              std::size_t last, const std::string& what) {
  const std::size_t n = recording.frames.size();
  if (first > last || last >= n) {
    throw std::invalid_argument(what + ": frames [" + std::to_string(first) + ", " +
                                std::to_string(last) + "] lie outside the motion's " +
                                std::to_string(n) + " frames (0-" + std::to_string(n ? n - 1 : 0) +
                                ")");
  }
  formats::Recording out;
  out.joints = recording.joints;
  out.metadata = recording.metadata;
  out.frames.assign(recording.frames.begin() + static_cast<std::ptrdiff_t>(first),
                    recording.frames.begin() + static_cast<std::ptrdiff_t>(last) + 1);
  for (const formats::Segment& s : recording.segments) {
    if (s.last_frame < first || s.first_frame > last) continue;
    formats::Segment t = s;
    t.first_frame = std::max(s.first_frame, first) - first;
    t.last_frame = std::min(s.last_frame, last) - first;
    out.segments.push_back(t);
  }
  return out;
}

}  // namespace puppet::trainer
