// Which joint names OSC 1.0 takes as an address part: every character the spec reserves, the
// space, control and non-ASCII bytes refused, each reported at its byte; everything else kept.
#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>

#include "osc/osc_names.h"

using puppet::formats::osc_name_problem;

TEST_CASE("names that real rigs use are valid OSC address parts") {
  for (const char* name : {"Hips", "Ear1.L", "b_Root_00", "mixamorig:LeftArm", "Bone.001", "tail-2",
                           "Neck_end", "a~b", "x(1)", "<L>", "Ear|L", "\"q\"", "%&'+;=@"}) {
    INFO(name);
    CHECK(osc_name_problem(name).empty());
  }
}

TEST_CASE("every character OSC reserves is refused, naming it and its byte") {
  for (const char c : std::string("#*,/?[]{}")) {
    const std::string name = std::string("Ear") + c + "L";
    INFO(name);
    CHECK(osc_name_problem(name) == std::string("has '") + c + "' at byte 3");
  }
  CHECK(osc_name_problem("Left Ear") == "has a space at byte 4");
  CHECK(osc_name_problem("") == "is empty");
  CHECK(osc_name_problem("Ear\tL") == "has the control byte 0x09 at byte 3");
  CHECK(osc_name_problem("Ear\x7f") == "has the control byte 0x7f at byte 3");
  CHECK(osc_name_problem("Oreille\xc3\xa9") == "has a non-ASCII byte 0xc3 at byte 7");
}

TEST_CASE("a skeleton with one bad name is refused naming that joint") {
  puppet::formats::Skeleton s;
  s.joints = {{"Root", -1, {}, {}, false}, {"Ear L", 0, {0, 10, 0}, {}, false}};
  CHECK_THROWS_WITH(puppet::formats::require_osc_joint_names(s),
                    Catch::Contains("joint 1 'Ear L' cannot be an OSC address part") &&
                        Catch::Contains("has a space at byte 3"));
  s.joints[1].name = "EarL";
  CHECK_NOTHROW(puppet::formats::require_osc_joint_names(s));
}
