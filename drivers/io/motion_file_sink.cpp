#include "io/motion_file_sink.h"

#include <stdexcept>

#include "core/files.h"
#include "inputs/inputs.h"
#include "io/motion_csv.h"

namespace puppet::drivers::io {

MotionFileSink::MotionFileSink(std::string path, formats::Skeleton skeleton, double fps)
    : path_(std::move(path)), skeleton_(std::move(skeleton)) {
  const std::string ext = formats::extension_of(path_);
  if (ext != "csv" && ext != "bvh" && ext != "gltf" && ext != "glb") {
    throw std::runtime_error(path_ + ": unknown output format '." + ext +
                             "' (use .bvh, .gltf, .glb or .csv)");
  }
  formats::check_writable(path_);
  motion_.name = "puppet";
  motion_.fps = fps;
  motion_.joint_count = skeleton_.size();
}

void MotionFileSink::add(const CharacterFrame& frame) {
  if (frame.joints.size() != skeleton_.size()) {
    throw std::invalid_argument("a frame of " + std::to_string(frame.joints.size()) +
                                " joints for a skeleton of " + std::to_string(skeleton_.size()));
  }
  // The data model keeps a translation per joint: the root's is the frame's, the others
  // keep their rest offsets (the runtime moves only the root).
  for (std::size_t j = 0; j < skeleton_.size(); ++j) {
    motion_.rotations.push_back(frame.joints[j].rotation);
    motion_.translations.push_back(j == 0 ? frame.root_translation_mm : skeleton_.joints[j].offset);
  }
  classes_.push_back(frame.class_name);
}

void MotionFileSink::finish() {
  if (formats::extension_of(path_) == "csv") {
    write_motion_csv(path_, skeleton_, motion_, classes_);
  } else {
    formats::save_character(path_, skeleton_, {motion_});
  }
}

ClassesFileSink::ClassesFileSink(std::string path) : path_(std::move(path)) {
  formats::check_writable(path_);
}

void ClassesFileSink::finish() {
  write_classes_csv(path_, classes_);
}

}  // namespace puppet::drivers::io
