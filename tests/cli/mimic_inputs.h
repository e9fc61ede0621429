// What the `puppet-run kinect mimic` tests run on: the tiny project's critter (its ears clip)
// as a glTF character with two clips, the tiny tracker, and real MSR Action3D depth for the
// simulated Kinect to play (60 frames of an empty room, then 108 of a person waving).
#pragma once

#include <string>

namespace puppet::test {

struct MimicInputs {
  std::string dir, tracker, depth;
  std::string character;  // critter.glb: "EarsUp" (90 frames, 2.97 s) and "Flick" (31, 1 s)
};

// A fresh scratch folder `name` holding the character; the tracker trained once per test
// program, in a scratch folder named after `program` (test programs run in parallel).
MimicInputs mimic_inputs(const std::string& program, const std::string& name);

// The frames the simulated Kinect sends before the person: a 2 s countdown ends with them.
constexpr std::size_t kEmptyRoomFrames = 60;

}  // namespace puppet::test
