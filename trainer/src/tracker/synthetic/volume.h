// The one solid the synthetic body is made of: a round cone (two spheres and the cone
// tangent to both, i.e. a capsule whose radius changes linearly along its axis) in a space
// stretched along three orthogonal axes. One primitive covers a capsule (equal radii), a
// tapered limb, an ellipsoid (zero length) and a torso piece of elliptic cross-section with
// flattened end caps. It is convex, so a ray's first hit is the nearest of the hits on its
// spheres and on the cone between the two tangent circles.
//
// Rays start at the camera's centre (the origin of camera space); the ray through a pixel is
// t * (u, v, 1), so the hit's t is directly the depth z in mm.
#pragma once

#include <cstdint>
#include <limits>

#include "model/geometry.h"

namespace puppet::trainer::tracker::synthetic {

struct Volume {
  // World (camera space) to local: local_i = dot(row[i], p - origin). The rows are the
  // local axes divided by the stretch along them.
  formats::Vec3 origin;
  formats::Vec3 row[3];
  double length = 0;                // local z of the second sphere's centre (the first is at 0)
  double radius0 = 1, radius1 = 1;  // local radii of the two spheres
  // The part this solid is of, the parts the labelling rule should give its surface (bit p
  // set: part p), and those adjoining them (a bone sharing a joint), for the agreement check.
  std::uint8_t part = 0;
  std::uint32_t accepts = 0, adjoining = 0;
  // World bounding box.
  formats::Vec3 low, high;
};

constexpr double kNoHit = std::numeric_limits<double>::infinity();

// A round cone from a (radius ra) to b (radius rb), circular in cross-section.
Volume round_cone(const formats::Vec3& a, const formats::Vec3& b, double ra, double rb);
// A round cone from a to b whose cross-section is an ellipse: radius r along `across`
// (made perpendicular to the axis), r * depth_ratio along the third axis; its end caps are
// squashed to cap_ratio of their radius along the axis (1: hemispheres).
Volume elliptic_round_cone(const formats::Vec3& a, const formats::Vec3& b, double ra, double rb,
                           const formats::Vec3& across, double depth_ratio, double cap_ratio);
// An ellipsoid with semi-axes `semi` along the orthonormal axes x, y, z.
Volume ellipsoid(const formats::Vec3& centre, const formats::Vec3& x, const formats::Vec3& y,
                 const formats::Vec3& z, const formats::Vec3& semi);

// The depth of the first hit of the ray t * dir (t > 0) on the solid; kNoHit when none.
double first_hit(const Volume& v, const formats::Vec3& dir);
// Whether the point lies inside the solid (or on its surface, within `slack_mm` in local
// units).
bool contains(const Volume& v, const formats::Vec3& p, double slack = 1e-6);

}  // namespace puppet::trainer::tracker::synthetic
