#include "mimic_inputs.h"

#include "inputs/inputs.h"
#include "test_paths.h"
#include "tiny_project.h"
#include "tiny_tracker.h"

namespace puppet::test {

MimicInputs mimic_inputs(const std::string& program, const std::string& name) {
  MimicInputs in;
  in.tracker = tiny_tracker(program + "_tracker");
  in.dir = scratch_dir(name);
  in.depth = shared_data("depth/msr-action3d/a01_s01_e01_sdepth.mat");
  const TinyProject tiny = make_tiny_project(in.dir);
  const formats::Character critter = formats::load_character(tiny.character);
  formats::Motion ears = critter.clips.at(0);
  ears.name = "EarsUp";
  // The same ears' rise and fall in a third of the time: every third frame, and the last.
  formats::Motion flick = ears;
  flick.name = "Flick";
  flick.rotations.clear();
  flick.translations.clear();
  std::vector<std::size_t> picks;
  for (std::size_t f = 0; f < ears.frame_count(); f += 3) picks.push_back(f);
  if (picks.back() != ears.frame_count() - 1) picks.push_back(ears.frame_count() - 1);
  for (std::size_t f : picks) {
    for (std::size_t j = 0; j < ears.joint_count; ++j) {
      flick.rotations.push_back(ears.rotation(f, j));
      flick.translations.push_back(ears.translation(f, j));
    }
  }
  in.character = in.dir + "/critter.glb";
  formats::save_character(in.character, critter.skeleton, {ears, flick});
  return in;
}

}  // namespace puppet::test
