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

puppet_user_frame Skeleton::step(const rtk::JointMode* modes) {
  puppet_user_frame user;
  rtk::SkeletonJob job;
  job.settings = &settings;
  job.joints = joints.data();
  job.modes = {modes, 20};
  job.state = &state;
  job.user = &user;
  job.swapped = &swapped;
  REQUIRE(job.Run());
  return user;
}

VoteLists::VoteLists(std::uint32_t c)
    : capacity(c), votes(20 * std::size_t{c}), nearby(2 * std::size_t{c}) {}

void VoteLists::add(int j, int n, int x, int y, int z, std::uint32_t w) {
  for (int i = 0; i < n; ++i) {
    REQUIRE(lists[j].count < capacity);
    votes[j * capacity + lists[j].count++] = {static_cast<int16_t>(x), static_cast<int16_t>(y),
                                              static_cast<int16_t>(z), 0, w};
  }
}

void VoteLists::run(const rt::Vec3Mm* hints, std::uint32_t hinted) {
  rtk::MeanShiftJob job;
  job.votes = {votes.data(), votes.size()};
  job.capacity = capacity;
  job.nearby = {nearby.data(), nearby.size()};
  job.lists = {lists, 20};
  job.joints = joints.data();
  job.iterations = 8;
  if (hints) job.hints = {hints, 20};
  job.hinted = hinted;
  job.modes = {modes, 20};
  REQUIRE(job.Run());
}

}  // namespace puppet::test::tracker
