// Small files in each dataset's format, made here so the tests know every value in them.
// Coordinates follow simple formulas of (frame, line) so a test can recompute them.
#pragma once

#include <string>

namespace puppet::test {

struct Fixture {
  std::string name;  // a file name in the dataset's own pattern
  std::string content;
};

// MSR Action3D: 2 frames x 20 lines "x y z c". Line k of frame f: x = 0.01 (k+1) + f,
// y = -0.01 (k+1), z = 2.5 + 0.1 f; c = 0 on line 2 (ShoulderCenter), 0.25 on line 3 (Spine),
// 1 elsewhere; frame 1's line 19 (Head) is "0 0 0 0".
Fixture msr_fixture();
double msr_x(int frame, int line);

// UTKinect: rows numbered 10, 12, 12 (a duplicate with other values), 15; joint j of a row
// numbered n is at (0.1 j, 0.001 n, 2 + 0.01 j), except the duplicate (all x + 5). Trailing
// spaces as upstream.
Fixture utkinect_fixture();
// actionLabel.txt for it: walk 10-12, carry NaN, throw 13-20, sitDown 100-200, and another block.
std::string utkinect_labels();

// MSRC-12: 3 rows at t = 1000000, 1033000, 1066000 us; row 0 all zeros (no user); in rows 1, 2
// joint j is at (0.01 j, 0.5 + r, 2.0) with w = 1 except joint 3 (w = 0).
Fixture msrc12_fixture();

// Labanotation: 2 rows at ticks 5000, 338000 with the trailing comma; joint j at
// (0.02 j - 0.2, 0.1 r, 1.5), trackingState j % 3.
Fixture labanotation_fixture();

// NTU: 3 frames; frame 0 body id 7; frame 1 bodies 9 then 7; frame 2 no body. Body id b,
// frame f, joint j at (0.01 j + f, b / 10, 3.0), trackingState 2 (1 for j = 0 of body 9).
Fixture ntu_fixture();

}  // namespace puppet::test
