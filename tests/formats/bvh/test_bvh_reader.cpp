// The reader on the hand-made fixtures: structure, channel orders, units, line endings,
// End Site naming, several roots.
#include <catch2/catch.hpp>

#include "bvh/bvh.h"
#include "bvh_test_support.h"
#include "test_paths.h"

using namespace puppet::formats;
using puppet::test::bvh_fixture_text;
using puppet::test::fixture;
using puppet::test::replaced;
using puppet::test::with_line_endings;

using C = BvhChannel;

TEST_CASE("bvh: a 3-joint chain with an unusual channel order") {
  const BvhFile f = read_bvh(fixture("bvh/chain_unusual_order.bvh"));
  REQUIRE(f.skeleton.size() == 4);
  REQUIRE_NOTHROW(f.skeleton.validate());
  CHECK(f.skeleton.name == "chain_unusual_order");
  const auto& j = f.skeleton.joints;
  CHECK(j[0].name == "Pelvis");
  CHECK(j[1].name == "Mid");
  CHECK(j[2].name == "Tip");
  CHECK(j[3].name == "Tip_End");
  CHECK(j[0].parent == -1);
  CHECK(j[1].parent == 0);
  CHECK(j[2].parent == 1);
  CHECK(j[3].parent == 2);
  CHECK(!j[2].is_end_site);
  CHECK(j[3].is_end_site);
  CHECK(j[1].offset == Vec3{0, 100, 0});  // centimetres by default
  CHECK(j[3].offset == Vec3{0, 0, 50});
  CHECK(f.channels[0] == std::vector<C>{C::Yrotation, C::Xposition, C::Zrotation, C::Yposition,
                                        C::Xrotation, C::Zposition});
  CHECK(f.channels[1] == std::vector<C>{C::Xrotation, C::Yrotation, C::Zrotation});
  CHECK(f.channels[2] == std::vector<C>{C::Yrotation, C::Xrotation});
  CHECK(f.channels[3].empty());
  CHECK(f.total_channels() == 11);
  CHECK(f.frame_count == 3);
  CHECK(f.frame_time_s == 0.04);
  REQUIRE(f.values.size() == 33);
  CHECK(f.values[11] == 90);     // frame 2, first value, as read
  CHECK(f.values[27] == 0.001);  // "1e-3", exponent form
  CHECK(f.values[32] == 15.125);
}

TEST_CASE("bvh: the unit scale applies to offsets only; values stay in file units") {
  const std::string text = bvh_fixture_text("chain_unusual_order.bvh");
  const BvhFile metres = parse_bvh(text, "m.bvh", {1000});
  const BvhFile mm = parse_bvh(text, "mm.bvh", {1});
  CHECK(metres.skeleton.joints[1].offset == Vec3{0, 10000, 0});
  CHECK(mm.skeleton.joints[1].offset == Vec3{0, 10, 0});
  CHECK(metres.scale_to_mm == 1000);
  CHECK(metres.values == mm.values);
  const BvhFile odd = parse_bvh(text, "odd.bvh", {25.4});  // inches
  CHECK(odd.skeleton.joints[2].offset.x == Approx(254));
  CHECK_THROWS_AS(parse_bvh(text, "x.bvh", {0}), std::invalid_argument);
  CHECK_THROWS_AS(parse_bvh(text, "x.bvh", {-10}), std::invalid_argument);
  CHECK_THROWS_AS(parse_bvh(text, "x.bvh", {std::nan("")}), std::invalid_argument);
}

TEST_CASE("bvh: CRLF, CR and mixed line endings read the same, with the same line numbers") {
  const std::string lf = bvh_fixture_text("chain_unusual_order.bvh");
  const BvhFile reference = parse_bvh(lf, "lf.bvh");
  std::string mixed;  // the endings of ../shared/data/bvh/cmu/131_01.bvh, and a lone CR too
  int line = 0;
  for (char c : lf) {
    if (c == '\n') {
      mixed += (++line % 3 == 0) ? "\r" : (line < 20 ? "\r\n" : "\n");
    } else {
      mixed += c;
    }
  }
  for (const std::string& text :
       {with_line_endings(lf, "\r\n"), with_line_endings(lf, "\r"), mixed}) {
    const BvhFile f = parse_bvh(text, "variant.bvh");
    CHECK(f.channels == reference.channels);
    CHECK(f.values == reference.values);
    CHECK(f.skeleton.joints[2].offset == reference.skeleton.joints[2].offset);
    // A broken row is reported at its own line in every variant.
    try {
      parse_bvh(replaced(text, "45.5 -60", "45.5"), "variant.bvh");
      FAIL("a short row was accepted");
    } catch (const FormatError& e) {
      CHECK(e.where().line == 26);
    }
  }
}

TEST_CASE("bvh: 6-channel joints anywhere, CHANNELS 0, and unique End Site names") {
  const BvhFile f = read_bvh(fixture("bvh/six_channel.bvh"));
  REQUIRE_NOTHROW(f.skeleton.validate());
  std::vector<std::string> names;
  for (const auto& j : f.skeleton.joints) names.push_back(j.name);
  // The joint literally named "Arm_End" takes that name from Arm's End Sites.
  CHECK(names ==
        std::vector<std::string>{"Base", "Arm", "Arm_End2", "Arm_End3", "Arm_End", "Arm_End_End"});
  CHECK(f.skeleton.joints[2].is_end_site);
  CHECK(f.skeleton.joints[3].is_end_site);
  CHECK(!f.skeleton.joints[4].is_end_site);
  CHECK(f.skeleton.joints[4].parent == 0);
  CHECK(f.channels[1].size() == 6);
  CHECK(f.channels[1][0] == C::Zrotation);
  CHECK(f.channels[4].empty());
  CHECK(f.total_channels() == 12);
  CHECK(f.skeleton.joints[0].offset == Vec3{10, 20, 30});
}

TEST_CASE("bvh: several ROOT blocks make several trees; names may hold spaces") {
  const BvhFile f = read_bvh(fixture("bvh/two_roots.bvh"));
  REQUIRE(f.skeleton.size() == 4);
  REQUIRE_NOTHROW(f.skeleton.validate());
  CHECK(f.skeleton.joints[0].name == "Left Hand");
  CHECK(f.skeleton.joints[1].name == "Left Hand_End");
  CHECK(f.skeleton.joints[2].name == "Right Hand");
  CHECK(f.skeleton.joints[2].parent == -1);
  CHECK(f.skeleton.joints[3].parent == 2);
  CHECK(f.total_channels() == 7);
  CHECK(f.values.size() == 14);
  CHECK(f.frame_time_s == 0.5);
}

TEST_CASE("bvh: leniencies: a UTF-8 BOM, case of channel names, '{' on the name's line") {
  std::string text = bvh_fixture_text("chain_unusual_order.bvh");
  text = "\xEF\xBB\xBF" +
         replaced(text, "Xrotation Yrotation Zrotation", "XROTATION yrotation Zrotation");
  text = replaced(text, "JOINT Mid\n\t{", "JOINT Mid {");
  const BvhFile f = parse_bvh(text, "lenient.bvh");
  CHECK(f.skeleton.joints[1].name == "Mid");
  CHECK(f.channels[1] == std::vector<C>{C::Xrotation, C::Yrotation, C::Zrotation});
}

TEST_CASE("bvh: zero frames, and joints without channels") {
  const std::string text =
      "HIERARCHY\nROOT A\n{\nOFFSET 0 0 0\nJOINT B\n{\nOFFSET 1 0 0\n}\n}\nMOTION\nFrames: 0\n"
      "Frame Time: 0.01\n";
  const BvhFile f = parse_bvh(text, "empty.bvh");
  CHECK(f.skeleton.size() == 2);
  CHECK(f.frame_count == 0);
  CHECK(f.values.empty());
  CHECK(f.total_channels() == 0);
}
