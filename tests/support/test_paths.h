// Where tests find their inputs and put their outputs.
#pragma once

#include <string>

namespace puppet::test {

// ../shared/data (or $PUPPET_SHARED_DATA when set).
std::string shared_data_dir();
std::string shared_data(const std::string& relative);  // shared_data_dir() + "/" + relative
// tests/fixtures, the project's own hand-made or generated inputs.
std::string fixture(const std::string& relative);
// A fresh, empty directory under the build tree for one test's outputs.
std::string scratch_dir(const std::string& name);
// The build tree's bin/ (puppet-train, puppet-run) for tests that run the executables.
std::string bin_dir();

}  // namespace puppet::test
