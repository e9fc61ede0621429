// A small project made on the spot for tests that must not need ../shared/data: a
// critter (BVH: a trunk, a head with two ears, four legs) with an ear clip, and Kinect v1
// recordings of a person raising both arms (project-made, by forward kinematics of the
// canonical user pose).
#pragma once

#include <string>

namespace puppet::test {

struct TinyProject {
  std::string dir;
  std::string character;  // critter.bvh, one clip "EarsUp"
  std::string raise;      // raise.rec: arms down, up, down
  std::string stand;      // stand.rec: standing, swaying a little
  // A project using all three (a pair, two classes), its keys in a fixed order so tests can
  // replace a line.
  std::string toml;
};

TinyProject make_tiny_project(const std::string& dir);

}  // namespace puppet::test
