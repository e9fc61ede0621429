// ClassifyJob's scratch and outputs for one model, owned: the tests' stand-in for the
// workspace the runtime's caller gives. Needs the runtime alone (the golden test uses it).
#pragma once

#include <cstdint>
#include <vector>

#include "jobs/classify_job.h"

namespace puppet::test {

struct ClassifyScratch {
  explicit ClassifyScratch(const rt::ClassifierHeader& h)
      : scaled(h.scaled_dims),
        input(h.dims),
        kernel(h.support_vectors),
        decisions(rt::class_pairs(h.classes)),
        votes(h.classes) {}

  // The job on `features`, every span pointing here; the winner goes to `winner`.
  rt::ClassifyJob job(const rt::ClassifierModel& model, const std::vector<rt::q24_t>& features) {
    rt::ClassifyJob j;
    j.model = model;
    j.features = {features.data(), features.size()};
    j.scaled = {scaled.data(), scaled.size()};
    j.input = {input.data(), input.size()};
    j.kernel = {kernel.data(), kernel.size()};
    j.votes = {votes.data(), votes.size()};
    j.decision_values = {decisions.data(), decisions.size()};
    j.winner = &winner;
    return j;
  }

  std::vector<std::int32_t> scaled, input, kernel, decisions;
  std::vector<std::uint16_t> votes;
  std::int32_t winner = -1;
};

}  // namespace puppet::test
