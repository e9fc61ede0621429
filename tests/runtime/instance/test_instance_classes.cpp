// The class over time: the switch follows the rule (a new class only after winning
// switch_frames frames in a row, the tiny model's 3), the clip of the new class fades in
// over the cross-fade frames, and the joint its clip owns follows the clip.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "instance_harness.h"
#include "tiny_model.h"

using namespace puppet;

namespace {

// The left forearm up (phase pi / 2) for a while, then down again.
puppet_user_frame frame_at(int f) {
  const bool raised = f >= 20 && f < 80;
  return test::standing_user(raised ? 3.14159265 / 2 : -3.14159265 / 2);
}

}  // namespace

TEST_CASE("classes: the switching rule, the cross-fade, the owned joint") {
  const test::ModelBytes model = test::tiny_model();
  test::Harness h(model);
  std::vector<int> winners;
  int switches = 0, wave_frames = 0;
  std::vector<std::int32_t> before;
  for (int f = 0; f < 120; ++f) {
    const int was = h.pose().class_index;
    REQUIRE(h.step(frame_at(f)) == PUPPET_OK);
    const puppet_frame_trace t = h.trace();
    winners.push_back(t.winner);
    const int now = h.pose().class_index;
    if (f == 0) CHECK(now == 0);  // the start class: idle
    if (now != was && f > 0) {
      ++switches;
      // The new class won the last three frames.
      INFO("frame " << f << ": switch " << was << " -> " << now);
      REQUIRE(winners.size() >= 3);
      for (std::size_t k = winners.size() - 3; k < winners.size(); ++k) CHECK(winners[k] == now);
    }
    if (now == 1) ++wave_frames;
    // The tail (joint 4) is owned by "wave": it rests while idle, moves while waving.
    if (f > 0 && now == 0 && f < 20) {
      CHECK(test::angle_between_q30(&before[16], &h.rotations()[16]) == 0);
    }
    before = h.rotations();
  }
  // Up, then down: wave, then idle again.
  CHECK(switches == 2);
  CHECK(wave_frames > 40);
  CHECK(h.pose().class_index == 0);
}

TEST_CASE("classes: the trace reports the cross-fade's weight and the class fading out") {
  const test::ModelBytes model = test::tiny_model();
  test::Harness h(model);
  const std::uint32_t frames = h.info().crossfade_frames;  // the tiny model's 10
  REQUIRE(frames == 10);
  int fades = 0;
  int from = -1;           // the class the running fade started from
  std::uint32_t into = 0;  // steps since the last switch (0: none yet)
  for (int f = 0; f < 120; ++f) {
    const int was = h.pose().class_index;
    REQUIRE(h.step(frame_at(f)) == PUPPET_OK);
    if (h.pose().class_index != was) {
      ++fades;
      from = was;
      into = 0;
    }
    if (fades > 0) ++into;
    const puppet_frame_trace t = h.trace();
    INFO("frame " << f << ", step " << into << " of the fade from " << from);
    if (fades > 0 && into < frames) {
      // The k-th frame of the fade gives the new class k / crossfade_frames, rounded down.
      CHECK(t.fade_weight_q15 == 32768u * into / frames);
      CHECK(t.fading_class_index == from);
    } else {
      CHECK(t.fade_weight_q15 == 32768);
      CHECK(t.fading_class_index == -1);
    }
  }
  CHECK(fades == 2);
}
