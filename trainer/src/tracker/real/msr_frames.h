// Real depth for the tracker: MSR Action3D's depth maps (background already cut) paired with
// the reference tracker's skeleton of every frame, turned into labelled frames: depth in mm,
// each person pixel labelled by the body-part rule from the reference joints.
//
// The depth maps are not in millimetres (docs/formats/depth-maps.md): a value is a count of
// about 5 mm. fit_depth_scale measures it against the reference skeletons rather than
// taking it on trust: over joints that lie on the visible surface (the head), the joint's
// depth is an affine function of the value at its pixel, z = scale * value + inset, with the
// inset the depth of the joint behind the surface.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "depth/depth_maps.h"
#include "tracker/depth_camera.h"
#include "tracker/labelled_frame.h"

namespace puppet::trainer::tracker {

struct DepthSkeletonPair {
  std::string depth_path;     // .../aAA_sSS_eEE_sdepth.mat
  std::string skeleton_path;  // .../aAA_sSS_eEE_skeleton3D.txt
  std::string stem;           // aAA_sSS_eEE
  int action = 0, subject = 0, repetition = 0;
};

// Every depth file in `depth_dir` with its skeleton twin in `skeleton_dir`, of the subjects
// given (empty: all), sorted by stem. A depth file without a twin is skipped (the count of
// them is returned in `unpaired` when given).
std::vector<DepthSkeletonPair> find_msr_pairs(const std::string& depth_dir,
                                              const std::string& skeleton_dir,
                                              const std::set<int>& subjects,
                                              std::size_t* unpaired = nullptr);

using formats::kMsrMillimetresPerCount;  // the default where no fit is asked for

struct DepthScaleFit {
  double mm_per_count = kMsrMillimetresPerCount;
  double inset_mm = 0;  // the joint's depth behind the surface
  double rms_mm = 0;    // of the fit's residuals
  std::size_t samples = 0;
};
// Least squares over the head joints (confidence >= 0.5) of every `frame_step`-th frame of
// the pairs, against the median value of the 3 x 3 pixels around the joint's projection.
DepthScaleFit fit_depth_scale(const std::vector<DepthSkeletonPair>& pairs,
                              const DepthCamera& camera, int frame_step);

struct RealFrameOptions {
  double mm_per_count = kMsrMillimetresPerCount;
  int frame_step = 1;  // every n-th frame
};

// The pair's frames, labelled. Throws FormatError when either file is malformed or their
// frame counts differ. Frames whose reference skeleton is missing (every joint at the
// origin: an upstream defect) are left out.
std::vector<LabelledFrame> read_msr_frames(const DepthSkeletonPair& pair, const DepthCamera& camera,
                                           const RealFrameOptions& options);

}  // namespace puppet::trainer::tracker
