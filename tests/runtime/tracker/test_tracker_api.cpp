// The API's contract: init on a workspace too small, misaligned or not given; reset back to
// the state after init; the trace before any step; and the same frames giving the same bits
// on a fresh tracker and after a reset.
#include <catch2/catch.hpp>

#include <cstring>

#include "tracker_fixtures.h"

using namespace puppet;
using namespace puppet::test::tracker;
using puppet::test::ModelBytes;

TEST_CASE("init refuses what it cannot use") {
  const ModelBytes file = bytes_of(hand_tracker());
  std::size_t bytes = 0;
  REQUIRE(puppet_tracker_workspace_size(file.data(), file.size(), &bytes) == PUPPET_OK);
  CHECK(puppet_tracker_workspace_size(file.data(), file.size(), nullptr) ==
        PUPPET_ERROR_NULL_ARGUMENT);
  ModelBytes workspace(bytes + 8);
  puppet_tracker* t = nullptr;
  CHECK(puppet_tracker_init(workspace.data(), bytes - 1, file.data(), file.size(), &t) ==
        PUPPET_ERROR_WORKSPACE_TOO_SMALL);
  CHECK(t == nullptr);
  CHECK(puppet_tracker_init(workspace.data() + 4, bytes, file.data(), file.size(), &t) ==
        PUPPET_ERROR_MISALIGNED);
  CHECK(puppet_tracker_init(nullptr, bytes, file.data(), file.size(), &t) ==
        PUPPET_ERROR_NULL_ARGUMENT);
  ModelBytes damaged = file;
  damaged[40] ^= 1;
  CHECK(puppet_tracker_init(workspace.data(), bytes, damaged.data(), damaged.size(), &t) ==
        PUPPET_ERROR_CHECKSUM);
  CHECK(puppet_tracker_init(workspace.data(), bytes, file.data(), file.size(), &t) == PUPPET_OK);
  CHECK(t != nullptr);
  puppet_tracker_trace trace;
  REQUIRE(puppet_tracker_trace_get(t, &trace) == PUPPET_OK);
  CHECK(trace.person_found == 0);
  CHECK(trace.sampled_pixels == 0);
  CHECK(puppet_tracker_trace_get(t, nullptr) == PUPPET_ERROR_NULL_ARGUMENT);
  CHECK(puppet_tracker_reset(nullptr) == PUPPET_ERROR_NULL_ARGUMENT);
}

TEST_CASE("reset is the state after init: the same frames give the same bits") {
  TrackerRun run(bytes_of(hand_tracker()));
  const auto frames = [](int i) {
    Scene s = room();
    stand(&s, 20 + 7 * i, 45 + 7 * i, static_cast<std::uint16_t>(2400 + 5 * i));
    if (i % 3 == 0) s.box(30 + 7 * i, 90, 50 + 7 * i, 100, 2100);  // an arm forward
    return s;
  };
  std::vector<puppet_user_frame> first;
  for (int i = 0; i < 25; ++i) first.push_back(run.step(frames(i).image()));
  REQUIRE(puppet_tracker_reset(run.tracker()) == PUPPET_OK);
  int present = 0;
  for (int i = 0; i < 25; ++i) {
    const puppet_user_frame again = run.step(frames(i).image());
    INFO("frame " << i);
    CHECK(std::memcmp(&again, &first[i], sizeof again) == 0);
    present += again.user_present;
  }
  CHECK(present == 20);  // all but the 5 background frames
}
