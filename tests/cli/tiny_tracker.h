// Trackers trained by puppet-train once per test process, for the CLI tests that run depth
// through puppet-run:
// - tiny_tracker: models/tracker/tiny.toml (two seconds, synthetic depth alone): it finds a
//   person in MSR depth, but places few joints well enough to call them tracked, so a model
//   it drives barely moves. The target defines PUPPET_TINY_TRACKER_RECIPE.
// - small_real_tracker: one small tree from real MSR depth (subjects 1 and 7, every sixth
//   frame: the forest test_tracker_realdata scores), about twenty seconds; its arms and
//   shoulders are tracked, so a model follows the person. Needs ../shared/data.
#pragma once

#include <string>

namespace puppet::test {

// The trained tracker file's path, in the scratch folder `scratch_name` (one per test program,
// as they run in parallel); the test fails if training does. Later calls return the first path.
const std::string& tiny_tracker(const std::string& scratch_name);
const std::string& small_real_tracker(const std::string& scratch_name);

}  // namespace puppet::test
