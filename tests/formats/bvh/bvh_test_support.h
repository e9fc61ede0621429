// Helpers shared by the BVH tests: fixtures as text, text surgery, and the round-trip
// comparison every BVH -> BVH test makes.
#pragma once

#include <string>

#include "bvh/bvh.h"

namespace puppet::test {

std::string bvh_fixture_text(const std::string& name);  // tests/fixtures/bvh/<name>
// `text` with the first `from` replaced by `to`; the test fails when `from` is absent.
std::string replaced(std::string text, const std::string& from, const std::string& to);
// Every line ending of `text` (LF) replaced by `ending`.
std::string with_line_endings(const std::string& text, const std::string& ending);

// Same structure (names, parents, end sites, channels, frame count and time, scale) and
// every offset (in file units) and value within half a unit of the last written decimal.
void require_same_bvh(const formats::BvhFile& a, const formats::BvhFile& b, int decimals);

// format -> parse of `file`, then require_same_bvh against it.
formats::BvhFile round_trip(const formats::BvhFile& file, int decimals);

}  // namespace puppet::test
