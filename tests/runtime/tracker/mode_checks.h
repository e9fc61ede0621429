// Joint j's mode after VoteLists::run() as the mean-shift tests check it (Catch2; not in the
// fixtures library, which bench_tracker also compiles without Catch2).
#pragma once

#include <catch2/catch.hpp>

#include "tracker_fixtures.h"

namespace puppet::test::tracker {

inline void check_mode(const VoteLists& v, int j, int x, int y, int z, int confidence) {
  INFO("joint " << j);
  CHECK(v.modes[j].position.x == x);
  CHECK(v.modes[j].position.y == y);
  CHECK(v.modes[j].position.z == z);
  CHECK(v.modes[j].confidence_q15 == confidence);
}

}  // namespace puppet::test::tracker
