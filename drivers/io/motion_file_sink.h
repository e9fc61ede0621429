// The file writers as motion sinks: they keep the frames and write at finish(), atomically
// (core/files.h), so a run that fails leaves no file. Their constructors refuse what would
// fail at the end (an unknown extension, a folder that cannot be written) before any frame.
#pragma once

#include <string>
#include <vector>

#include "io/motion_sink.h"
#include "model/motion.h"
#include "model/skeleton.h"

namespace puppet::drivers::io {

// The character's motion by the path's extension: .bvh, .gltf, .glb (formats'
// save_character) or .csv (motion_csv.h), at `fps`.
class MotionFileSink : public MotionSink {
 public:
  MotionFileSink(std::string path, formats::Skeleton skeleton, double fps);
  void add(const CharacterFrame& frame) override;
  void finish() override;

 private:
  std::string path_;
  formats::Skeleton skeleton_;
  formats::Motion motion_;
  std::vector<std::string> classes_;
};

// frame,class per frame (motion_csv.h).
class ClassesFileSink : public MotionSink {
 public:
  explicit ClassesFileSink(std::string path);
  void add(const CharacterFrame& frame) override { classes_.push_back(frame.class_name); }
  void finish() override;

 private:
  std::string path_;
  std::vector<std::string> classes_;
};

}  // namespace puppet::drivers::io
