// The swing: the minimal rotation taking one direction to another, as a rotation vector
// whose axis is perpendicular to both. User channels are swings of a bone from its rest
// direction.
#pragma once

#include "fixed/types.h"

namespace puppet::rt {

struct Swing {
  RotVecQ28 rotvec;   // angle in [0, pi] times the unit axis from x to
  bool axis_defined;  // false when no axis follows from the inputs (see swing_rotvec)
};

// The minimal rotation from `from` to `to` (unit vectors in q30; other lengths work, at
// the precision their products keep). Near zero angle it is exact (no 0/0): the axis is
// carried by from x to itself. When to = -from exactly, any axis perpendicular to from
// will do: the result is pi times one (built from the coordinate axis least aligned
// with from) and axis_defined is false; it is false too when an input is zero (result 0).
// Within 1.2 LSB up to pi/2 and 1.74 at pi (the cross product is kept exact, so the axis
// stays well defined right up to the half turn).
Swing swing_rotvec(Vec3Q30 from, Vec3Q30 to);

// The same rotation as a unit quaternion (the exp map of swing_rotvec).
QuatQ30 swing_quat(Vec3Q30 from, Vec3Q30 to);

}  // namespace puppet::rt
