// The solids of a posed body: a body shape laid around a Kinect v1 skeleton in camera space.
// Limbs are tapered round cones along their bones, hands and feet flattened ones reaching
// past their joints, the head an ellipsoid below the head joint, the torso two pieces of
// elliptic cross-section (pelvis to waist, waist to the shoulders' line) that follow the
// shoulders' and the hips' own left-right lines, so a twist between them shows.
//
// The torso is placed from the four tracked corner joints (shoulders, hips), not from the
// hip centre, spine and shoulder centre, which a reference tracker infers and may put well
// inside or in front of the body (docs/tracker/synthetic.md); the same construction serves
// synthetic skeletons and real reference ones, so a calibration against real silhouettes
// measures the shapes, not the construction.
#pragma once

#include <vector>

#include "tracker/body_parts.h"
#include "tracker/synthetic/body_shape.h"
#include "tracker/synthetic/volume.h"

namespace puppet::trainer::tracker::synthetic {

// The solids of `body` posed at `joints` (camera space, mm).
std::vector<Volume> body_volumes(const BodyShape& body, const Joints& joints);

}  // namespace puppet::trainer::tracker::synthetic
