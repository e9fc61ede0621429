// Where the character's output frames go. puppet-run feeds every sink it was given the same
// frames, one add() per runtime step, and calls finish() after the last: a file writer keeps
// the frames and writes its file then (motion_file_sink.h), a stream sends each frame as it
// comes (osc_sink.h). Any mix of them serves one run.
#pragma once

#include "io/character_frame.h"

namespace puppet::drivers::io {

class MotionSink {
 public:
  virtual ~MotionSink() = default;
  virtual void add(const CharacterFrame& frame) = 0;
  // After the last frame; throws when the output cannot be written.
  virtual void finish() {}
};

}  // namespace puppet::drivers::io
