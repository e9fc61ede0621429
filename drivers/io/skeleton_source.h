// The slot for a depth-to-skeleton tracker. None exists yet; when one does, it implements
// this interface and the pipeline (io/frame_pipeline.h) calls it on every depth frame, so no
// driver code changes when it plugs in. Its output is the data model's UserFrame, in camera
// space and millimetres, for the joint set it names.
#pragma once

#include <vector>

#include "io/depth_frame.h"
#include "kinect/depth_to_mm.h"
#include "model/joint_sets.h"
#include "model/recording.h"

namespace puppet::drivers::io {

class SkeletonSource {
 public:
  virtual ~SkeletonSource() = default;
  virtual const formats::JointSet& joints() const = 0;
  // The users seen in one depth frame (empty: nobody). time_s is set by the tracker.
  virtual std::vector<formats::UserFrame> track(const DepthFrame& frame,
                                                const kinect::DepthToMm& to_mm) = 0;
};

}  // namespace puppet::drivers::io
