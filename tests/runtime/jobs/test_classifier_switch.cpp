// SwitchJob (runtime/src/jobs/switch_job.h) against the trainer's ClassSwitch
// (classify/switching.h): given the same decisions, the same class in force on every frame,
// bit for bit, for every rule, start class and model class order.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <random>

#include "classify/quantise_classifier.h"
#include "classify/switching.h"
#include "jobs/switch_job.h"

using namespace puppet;

namespace {

struct Frame {
  bool has_body;
  int winner;                       // class index
  std::vector<std::int32_t> model;  // decision values, Q16.16, the model's pair order
};

// Random frames for a model whose classes (labels) are a subset of `classes` in some order;
// decision values cluster around the margins tried, so the comparison is exercised at its
// edge (the grid step 2^-16 and both sides of it).
std::vector<Frame> random_frames(std::mt19937& rng, const std::vector<int>& labels,
                                 std::size_t count) {
  const std::size_t pairs = rt::class_pairs(labels.size());
  std::uniform_int_distribution<int> pick(0, static_cast<int>(labels.size()) - 1);
  std::uniform_int_distribution<int> near(-3, 3);
  std::uniform_int_distribution<int> kind(0, 9);
  const std::int32_t edges[] = {0, 6553, 6554, 16384, -3277, 65536};
  std::vector<Frame> out;
  for (std::size_t f = 0; f < count; ++f) {
    Frame frame;
    frame.has_body = kind(rng) != 0;
    frame.winner = labels[static_cast<std::size_t>(pick(rng))];
    for (std::size_t p = 0; p < pairs; ++p) {
      const int k = kind(rng);
      const std::int32_t edge = edges[static_cast<std::size_t>(k % 6)];
      const std::int32_t value = k < 6 ? edge + near(rng) : (kind(rng) - 5) * 20000;
      frame.model.push_back(k % 2 == 0 ? value : -value);
    }
    out.push_back(std::move(frame));
  }
  return out;
}

// The runtime's classes against the reference's on the same frames; returns the switches.
std::size_t compare(const std::vector<Frame>& frames, const std::vector<int>& labels,
                    std::size_t classes, const trainer::SwitchingRule& rule, int start) {
  trainer::SvmModel model;
  model.labels = labels;
  trainer::ClassSwitch reference(rule, classes, start);
  std::vector<rt::ClassRecord> records;
  for (int label : labels) records.push_back({static_cast<std::uint16_t>(label), 0});
  const rt::SwitchParams params = trainer::quantise_switching(rule, start);
  rt::SwitchState state;
  rt::switch_reset_state(params, &state);
  std::size_t switches = 0;
  for (const Frame& f : frames) {
    trainer::FrameDecision d;
    if (f.has_body) {
      std::vector<double> values;
      for (std::int32_t v : f.model) values.push_back(std::ldexp(v, -16));
      d = trainer::frame_decision(model, classes, f.winner, values);
    }
    const int before = reference.current();
    const int expected = reference.step(d);
    switches += expected != before;
    rt::SwitchJob job;
    job.params = &params;
    job.state = &state;
    job.has_body = f.has_body;
    job.winner = f.winner;
    job.decision_values = {f.model.data(), f.model.size()};
    job.classes = {records.data(), records.size()};
    REQUIRE(job.Run());
    REQUIRE(state.current == expected);
  }
  return switches;
}

}  // namespace

TEST_CASE("switch: the class in force is the reference's, frame by frame") {
  std::mt19937 rng(5);
  // Five project classes; the model has four of them (class 3 missing) in its own order.
  const std::vector<int> labels = {2, 0, 4, 1};
  std::size_t frames = 0, switches = 0;
  for (std::size_t n : {0u, 1u, 2u, 3u, 5u}) {
    for (double margin : {0.0, 0.1, 0.25, -0.05, 1.0}) {
      for (int start : {-1, 0, 3, 4}) {
        const std::vector<Frame> f = random_frames(rng, labels, 400);
        switches += compare(f, labels, 5, {n, margin}, start);
        frames += f.size();
      }
    }
  }
  std::printf("[measured] switching: %zu frames, %zu switches, all equal to ClassSwitch\n", frames,
              switches);
  CHECK(switches > 100);  // the rule was exercised, not just held
}

TEST_CASE("switch: the margin is rounded up, so the comparison is exact") {
  const rt::SwitchParams p = trainer::quantise_switching({3, 0.1}, 2);
  CHECK(p.margin_q16 == 6554);  // 0.1 * 65536 = 6553.6
  CHECK(std::ldexp(p.margin_q16 - 1, -16) < 0.1);
  CHECK(std::ldexp(p.margin_q16, -16) >= 0.1);
  CHECK(trainer::quantise_switching({3, 0.25}, 2).margin_q16 == 16384);
  CHECK(trainer::quantise_switching({3, -0.1}, 2).margin_q16 == -6553);
  CHECK(p.switch_frames == 3);
  CHECK(p.start_class == 2);
}

TEST_CASE("switch: Validate needs the state, and decisions only with a winner") {
  const rt::SwitchParams params = trainer::quantise_switching({2, 0.1}, 0);
  rt::SwitchState state;
  rt::switch_reset_state(params, &state);
  CHECK(state.current == 0);
  CHECK(state.candidate == -1);
  rt::SwitchJob job;
  job.params = &params;
  job.state = &state;
  CHECK(job.Run());  // no body: nothing needed
  job.has_body = true;
  job.winner = 1;
  CHECK_FALSE(job.Validate());  // a winner but no decisions
  const rt::ClassRecord classes[3] = {{0, 0}, {1, 0}, {2, 0}};
  const std::int32_t values[3] = {-65536, 0, 0};
  job.classes = {classes, 3};
  job.decision_values = {values, 2};
  CHECK_FALSE(job.Validate());
  job.decision_values = {values, 3};
  CHECK(job.Run());
  CHECK(state.candidate == 1);
  CHECK(job.Run());
  CHECK(state.current == 1);
  job.state = nullptr;
  CHECK_FALSE(job.Validate());
}
