// The picture of a run a person looks at: a sheet of frames in one PNG, each cell the user's
// skeleton (as the sensor sees them) beside the character's pose at the same moment, so the
// ears can be seen following the hands and the walk showing as a walk. Drawn with cairo.
//
// The cells sample the character's motion evenly from its first frame to its last; each
// takes the user frame recorded at or before its time (formats::replay_order, the rule
// puppet-run replays by). One scale for all user cells and one for all character cells, so
// sizes compare across the sheet. Each side's highlighted joints keep their colour in every
// cell: the user's hands and the character joints they drive.
#pragma once

#include <string>
#include <vector>

#include "model/motion.h"
#include "model/recording.h"
#include "model/skeleton.h"

namespace puppet::trainer {

struct MotionSheetOptions {
  int columns = 4;
  int rows = 6;
  int cell_width = 400;  // pixels: the user on the left half, the character on the right
  int cell_height = 260;
  // Per motion frame, the class in force (puppet-run --classes), and the class names; empty
  // when not known.
  std::vector<int> classes;
  std::vector<std::string> class_names;
  // Character joints drawn in the highlight colours: [0] with the user's left hand's colour,
  // [1] with the right hand's (each the joint and everything below it). Empty: none.
  std::vector<std::string> highlight_left, highlight_right;
};

struct MotionSheet {
  int width = 0, height = 0;        // pixels
  std::vector<std::size_t> frames;  // the motion frame each cell shows, in reading order
};

// Writes the sheet atomically. Throws formats::FormatError (naming `path`) when it cannot
// be written, std::invalid_argument for an empty motion or recording, a motion that does
// not belong to the skeleton, a user joint set other than Kinect v1, or bad options.
MotionSheet write_motion_sheet(const std::string& path, const formats::Recording& user,
                               const formats::Skeleton& character, const formats::Motion& motion,
                               const MotionSheetOptions& options = {});

}  // namespace puppet::trainer
