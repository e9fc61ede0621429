// The writer: BVH -> BVH round trips at several precisions, the atomic file write, and the
// refusals that keep every written file readable.
#include <catch2/catch.hpp>
#include <filesystem>

#include "bvh/bvh.h"
#include "bvh_test_support.h"
#include "core/files.h"
#include "test_paths.h"

using namespace puppet::formats;
using Catch::Matchers::Contains;
using puppet::test::fixture;
using puppet::test::round_trip;

namespace {

const char* const kFixtures[] = {"chain_unusual_order.bvh", "six_channel.bvh", "two_roots.bvh"};

BvhFile chain() {
  return read_bvh(fixture("bvh/chain_unusual_order.bvh"));
}

}  // namespace

TEST_CASE("bvh writer: every fixture round-trips at 0 to 9 decimals and at several scales") {
  for (const char* name : kFixtures) {
    for (double scale : {10.0, 1000.0, 1.0, 25.4}) {
      const BvhFile f = read_bvh(fixture(std::string("bvh/") + name), {scale});
      for (int decimals : {0, 1, 3, 6, 9}) {
        INFO(name << " scale " << scale << " decimals " << decimals);
        round_trip(f, decimals);
      }
    }
  }
}

TEST_CASE("bvh writer: a written file is written again byte for byte") {
  for (const char* name : kFixtures) {
    const std::string once = format_bvh(read_bvh(fixture(std::string("bvh/") + name)), 4);
    CHECK(format_bvh(parse_bvh(once, "once.bvh"), 4) == once);
  }
}

TEST_CASE("bvh writer: number text is fixed-point, trimmed, and rounds to the precision") {
  BvhFile f = chain();
  f.values[0] = 0.123456789;
  f.values[1] = -0.0000001;  // rounds to zero: written "0", never "-0"
  f.values[2] = 1e9;
  f.values[3] = 2.5e-7;
  f.frame_time_s = 1.0 / 30;
  const std::string text = format_bvh(f, 6);
  CHECK_THAT(text, Contains("\n0.123457 0 1000000000 0 0 0 0 0 0 0 0\n"));
  CHECK_THAT(text, Contains("Frame Time: 0.03333333333333333\n"));  // exact
  CHECK_THAT(text, Contains("\tOFFSET 0 10 0\n"));
  CHECK_THAT(text,
             Contains("CHANNELS 6 Yrotation Xposition Zrotation Yposition Xrotation Zposition\n"));
  CHECK_THAT(text, Contains("\t\t\tEnd Site\n\t\t\t{\n\t\t\t\tOFFSET 0 0 5\n\t\t\t}\n"));
  CHECK(parse_bvh(text, "t.bvh").frame_time_s == 1.0 / 30);
}

TEST_CASE("bvh writer: write_bvh is atomic and reads back") {
  const std::string dir = puppet::test::scratch_dir("bvh_writer");
  const std::string path = dir + "/chain.bvh";
  write_bvh(path, chain(), 6);
  puppet::test::require_same_bvh(chain(), read_bvh(path), 6);
  CHECK_THROWS_AS(write_bvh(dir + "/no/such/dir/x.bvh", chain()), FormatError);
  // A refused file leaves the old one in place and no temporary behind.
  BvhFile bad = chain();
  bad.values[4] = std::nan("");
  CHECK_THROWS_AS(write_bvh(path, bad), std::invalid_argument);
  puppet::test::require_same_bvh(chain(), read_bvh(path), 6);
  std::size_t entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    (void)entry;
    ++entries;
  }
  CHECK(entries == 1);
}

TEST_CASE("bvh writer: refuses what would not read back") {
  auto refused = [](const BvhFile& f, const std::string& fragment, int decimals = 6) {
    try {
      format_bvh(f, decimals);
      FAIL("written; expected refusal: " << fragment);
    } catch (const std::invalid_argument& e) {
      CHECK_THAT(e.what(), Contains(fragment));
    }
  };
  BvhFile f = chain();
  refused(f, "decimals", 16);
  refused(f, "decimals", -1);
  f.values[3] = std::numeric_limits<double>::infinity();
  refused(f, "not finite or exceeds 1e9");
  f = chain();
  f.values[3] = 1.5e9;
  refused(f, "not finite or exceeds 1e9");
  f = chain();
  f.skeleton.joints[1].offset.y = 2e10;  // 2e9 file units
  refused(f, "exceeds 1e9");
  f = chain();
  f.values.pop_back();
  refused(f, "32 values for 3 frames of 11 channels");
  f = chain();
  f.channels.pop_back();
  refused(f, "3 channel lists for 4 joints");
  f = chain();
  f.frame_time_s = 0;
  refused(f, "frame time");
  f = chain();
  f.skeleton.joints[1].name = "Mid\tJoint";
  refused(f, "would not read back");
  f = chain();
  f.skeleton.joints[1].name = "Tip";
  refused(f, "duplicate joint name");
  f = chain();
  f.channels[3] = {BvhChannel::Xrotation};
  f.channels[2] = {BvhChannel::Xrotation};
  refused(f, "End Site 'Tip_End' is a root or has channels");
  f = chain();
  f.skeleton.joints[2].is_end_site = true;  // Tip, which has a child
  f.channels[2].clear();
  f.values.resize(3 * 9);
  refused(f, "End Site 'Tip' has a child");
  // Two trees interleaved: not depth-first.
  f = read_bvh(fixture("bvh/two_roots.bvh"));
  std::swap(f.skeleton.joints[1], f.skeleton.joints[2]);
  f.skeleton.joints[3].parent = 1;
  f.skeleton.joints[2].parent = 0;
  refused(f, "out of depth-first order");
  f = chain();
  f.scale_to_mm = 0;
  refused(f, "scale_to_mm");
}
