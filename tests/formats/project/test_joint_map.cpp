#include <catch2/catch.hpp>

#include "core/error.h"
#include "project/joint_map.h"
#include "test_paths.h"

using namespace puppet::formats;

TEST_CASE("joint map lines, comments and comma lists") {
  JointNameMap m = parse_joint_map(
      "# CMU as Kinect v1\r\n"
      "HandLeft = lhand   # the hand, not the wrist\r\n"
      "\r\n"
      "  ElbowLeft=LeftElbow , WristLeft = LeftWrist,\n"
      "Head = Upper Head\n",
      "cmu.map");
  REQUIRE(m.entries.size() == 4);
  CHECK(*m.source_of("HandLeft") == "lhand");
  CHECK(*m.source_of("ElbowLeft") == "LeftElbow");
  CHECK(*m.source_of("WristLeft") == "LeftWrist");
  CHECK(*m.source_of("Head") == "Upper Head");  // inner spaces are kept
  CHECK(m.source_of("HandRight") == nullptr);
  CHECK(m.entries[0].first == "HandLeft");  // file order kept

  JointNameMap cli = parse_joint_map("HandLeft=lhand,HandRight=rhand", "--map");
  CHECK(cli.entries.size() == 2);
  CHECK(parse_joint_map(format_joint_map(m), "again") == m);

  m.set("HandLeft", "LFingers");
  m.set("FootLeft", "LeftToe");
  CHECK(*m.source_of("HandLeft") == "LFingers");
  CHECK(m.entries.size() == 5);
}

TEST_CASE("joint map errors name the line") {
  auto line_of_error = [](const char* text) -> std::size_t {
    try {
      parse_joint_map(text, "bad.map");
    } catch (const FormatError& e) {
      return e.where().line;
    }
    return 0;
  };
  CHECK(line_of_error("HandLeft = lhand\nElbowLeft\n") == 2);
  CHECK(line_of_error("# c\n\nHandLeft = \n") == 3);
  CHECK(line_of_error("= lhand\n") == 1);
  CHECK(line_of_error("a = b = c\n") == 1);
  CHECK(line_of_error("HandLeft = lhand\nHandLeft = rhand\n") == 2);
  CHECK_THROWS_WITH(parse_joint_map("HandLeft = a\nHandLeft = b\n", "bad.map"),
                    Catch::Contains("already mapped at line 1"));
}

TEST_CASE("joint map files are written atomically and read back") {
  std::string dir = puppet::test::scratch_dir("joint_map");
  JointNameMap m;
  m.set("HipCenter", "Hips");
  m.set("Head", "Head");
  write_joint_map(dir + "/m.map", m);
  CHECK(read_joint_map(dir + "/m.map") == m);
  CHECK_THROWS_AS(read_joint_map(dir + "/absent.map"), FormatError);
}
