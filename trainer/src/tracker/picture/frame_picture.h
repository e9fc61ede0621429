// Pictures of labelled frames for people to look at: the tracker's training data (is the
// synthetic depth believable beside real depth?) and its evaluation (where did it fail?).
// A frame's person pixels are drawn shaded by depth (nearer is brighter), in grey or in
// their parts' colours (body_parts.h, part_colour), with the skeleton on top; pictures go on
// a sheet in a grid and out through the project's PNG writer (formats/src/image/png.h).
#pragma once

#include <string>
#include <vector>

#include "image/png.h"
#include "tracker/depth_camera.h"
#include "tracker/labelled_frame.h"

namespace puppet::trainer::tracker {

enum class PictureStyle {
  Depth,          // grey, shaded by depth
  Parts,          // each part's colour, shaded by depth
  DepthAndParts,  // the two side by side
};

struct PictureOptions {
  PictureStyle style = PictureStyle::DepthAndParts;
  int scale = 2;         // pixels of the picture per pixel of the frame
  bool skeleton = true;  // bones and joints (joints with confidence < 0.5 hollow)
  // Cut a window of this many frame pixels around the person (0: the whole frame).
  int crop_width = 0, crop_height = 0;
};

formats::RgbImage frame_picture(const LabelledFrame& frame, const DepthCamera& camera,
                                const PictureOptions& options = {});

// Pictures in rows of `columns`, `gap` pixels apart on a dark background, each in a cell as
// large as the largest picture.
formats::RgbImage picture_sheet(const std::vector<formats::RgbImage>& pictures, int columns,
                                int gap = 4);

// frame_picture written as a PNG (atomically; FormatError naming `path` on failure).
void write_frame_picture(const std::string& path, const LabelledFrame& frame,
                         const DepthCamera& camera, const PictureOptions& options = {});

}  // namespace puppet::trainer::tracker
