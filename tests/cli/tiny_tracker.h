// The tracker of models/tracker/tiny.toml, trained by puppet-train once per test process (two
// seconds): small, but it finds a person in MSR depth and places arms. For the CLI tests that
// run depth through puppet-run; the target defines PUPPET_TINY_TRACKER_RECIPE.
#pragma once

#include <string>

namespace puppet::test {

// The trained tracker file's path, in the scratch folder `scratch_name` (one per test program,
// as they run in parallel); the test fails if training does. Later calls return the first path.
const std::string& tiny_tracker(const std::string& scratch_name);

}  // namespace puppet::test
