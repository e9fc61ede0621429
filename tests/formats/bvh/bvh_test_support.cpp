#include "bvh_test_support.h"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/files.h"
#include "test_paths.h"

namespace puppet::test {

using formats::BvhFile;

std::string bvh_fixture_text(const std::string& name) {
  return formats::read_file(fixture("bvh/" + name));
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  INFO("replacing '" << from << "'");
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

std::string with_line_endings(const std::string& text, const std::string& ending) {
  std::string out;
  for (char c : text) {
    if (c == '\n') {
      out += ending;
    } else {
      out += c;
    }
  }
  return out;
}

// The written number is the value rounded to `decimals` places: off by at most half a unit
// of the last place, plus the rounding of the double arithmetic itself.
static bool within(double a, double b, int decimals) {
  const double bound = 0.5 * std::pow(10.0, -decimals);
  return std::fabs(a - b) <= bound * (1 + 1e-9) + 1e-12 * std::fabs(a);
}

void require_same_bvh(const BvhFile& a, const BvhFile& b, int decimals) {
  REQUIRE(a.skeleton.size() == b.skeleton.size());
  REQUIRE(a.channels == b.channels);
  REQUIRE(a.frame_count == b.frame_count);
  REQUIRE(a.frame_time_s == b.frame_time_s);
  REQUIRE(a.scale_to_mm == b.scale_to_mm);
  for (std::size_t j = 0; j < a.skeleton.size(); ++j) {
    const auto& ja = a.skeleton.joints[j];
    const auto& jb = b.skeleton.joints[j];
    INFO("joint " << j << " " << ja.name);
    REQUIRE(ja.name == jb.name);
    REQUIRE(ja.parent == jb.parent);
    REQUIRE(ja.is_end_site == jb.is_end_site);
    for (int axis = 0; axis < 3; ++axis) {
      REQUIRE(within(ja.offset[axis] / a.scale_to_mm, jb.offset[axis] / b.scale_to_mm, decimals));
    }
  }
  REQUIRE(a.values.size() == b.values.size());
  std::size_t bad = 0;
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    if (!within(a.values[i], b.values[i], decimals)) {
      if (bad++ == 0) FAIL_CHECK("value " << i << ": " << a.values[i] << " vs " << b.values[i]);
    }
  }
  REQUIRE(bad == 0);
}

BvhFile round_trip(const BvhFile& file, int decimals) {
  const std::string text = formats::format_bvh(file, decimals);
  BvhFile again = formats::parse_bvh(text, "round-trip.bvh", {file.scale_to_mm});
  require_same_bvh(file, again, decimals);
  return again;
}

}  // namespace puppet::test
