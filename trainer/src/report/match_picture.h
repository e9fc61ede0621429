// The match as a picture: the user's skeleton on the left, the character's on the right, each
// in the pose it was matched in and seen as rig_view.h chooses, both scaled to the same
// height; bones as lines, joints as dots with their names, and a curve from every matched
// user joint to its character joint, coloured by similarity (legend below). Unmatched joints
// are rings; joints no method matches (end sites, zero-length bones) small grey dots.
//
// One self-contained SVG element (no script, no external resource): written as a file by
// `puppet-train match --svg` and inlined as it is in report.html.
#pragma once

#include <string>
#include <vector>

#include "matching/match_types.h"

namespace puppet::trainer {

struct MatchPictureOptions {
  std::string title;             // first line, e.g. "kinect-v1 → Husky.glb"; may be empty
  double skeleton_height = 360;  // px, both skeletons
};

std::string match_picture_svg(const MatchRig& user, const MatchRig& character,
                              const MatchResult& result, const MatchPictureOptions& options = {});

// The bands of similarity the curves are coloured by, highest first: a pair falls in the first
// band whose `from` it reaches (the last band's is 0).
struct SimilarityBand {
  double from;
  const char* colour;
  const char* label;
};
const std::vector<SimilarityBand>& similarity_bands();
const SimilarityBand& similarity_band(double similarity);

}  // namespace puppet::trainer
