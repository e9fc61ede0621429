// The real project of the fit issue, made by the project from ../shared/data: MSR Action3D
// and UTKinect recordings as the user's labelled motions, the Quaternius Husky as the
// character, and one paired example for the ears: real two-hand-wave recordings with ear
// keyframes authored for them here (ears go up as the arms go up), as an animator would key
// a character to a performance.
#pragma once

#include <string>

namespace puppet::test {

struct HuskyProject {
  std::string project;    // the project file
  std::string ears_clip;  // the authored ear clip (a .glb of the Husky's skeleton)
};

// Writes the project into `dir` (paths inside are absolute). Needs ../shared/data.
HuskyProject write_husky_project(const std::string& dir);

}  // namespace puppet::test
