// Recordings the recording tests generate for themselves: built-in and custom joint sets,
// metadata with awkward characters, segments, every tracking state, values that need all 17
// significant digits.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "model/recording.h"

namespace puppet::test {

// Deterministic for a given seed.
formats::Recording sample_recording(const formats::JointSet& joints, std::size_t frames,
                                    std::uint32_t seed);
// A small custom joint set (a tail and two wings) with odd parent order and awkward names.
formats::JointSet custom_joint_set();
// One of each kind: kinect-v1, kinect-v2, custom, and an empty kinect-v1 recording.
std::vector<formats::Recording> sample_recordings();

// Bitwise equality of every value (so -0.0 and 0.0 differ), with Catch2 checks that say
// where two recordings differ. Ignores `truncated` and `truncated_at_byte`.
void require_same(const formats::Recording& a, const formats::Recording& b);

}  // namespace puppet::test
