// TrackerRun: the fixture that fails the current test when the tracker refuses a step.
#include <catch2/catch.hpp>

#include "tracker_fixtures.h"

namespace puppet::test::tracker {

TrackerRun::TrackerRun(const ModelBytes& file) : file_(file) {
  std::size_t bytes = 0;
  REQUIRE(puppet_tracker_workspace_size(file_.data(), file_.size(), &bytes) == PUPPET_OK);
  workspace_ = ModelBytes(bytes);
  REQUIRE(puppet_tracker_init(workspace_.data(), workspace_.size(), file_.data(), file_.size(),
                              &tracker_) == PUPPET_OK);
}

puppet_user_frame TrackerRun::step(const puppet_depth_image& image) {
  puppet_user_frame user;
  REQUIRE(puppet_tracker_step(tracker_, &image, &user) == PUPPET_OK);
  return user;
}

puppet_tracker_trace TrackerRun::trace() const {
  puppet_tracker_trace t;
  REQUIRE(puppet_tracker_trace_get(tracker_, &t) == PUPPET_OK);
  return t;
}

int mask_at(const puppet_tracker_trace& t, int col, int row) {
  return t.mask[row * kWidth + col];
}

}  // namespace puppet::test::tracker
