#include "jobs/features_job.h"

#include <string.h>

#include "jobs/features_body.h"
#include "jobs/features_window.h"

namespace puppet::rt {

namespace {

constexpr uint32_t kRateOne = 1u << 16;

// The body forgotten: state, ring and features back to "no body yet".
void forget(const FeatureJob& job) {
  memset(job.state, 0, sizeof(FeatureState));
  memset(job.history.data, 0, job.params->samples * sizeof(FeatureSample));
  memset(job.features.data, 0, kFeatureCount * sizeof(q24_t));
}

}  // namespace

bool FeatureJob::Validate() const {
  if (params == nullptr || state == nullptr) return false;
  if (!positions.usable() || !tracking.usable() || !history.usable() || !features.usable())
    return false;
  if (positions.size != kFeatureJoints || tracking.size != kFeatureJoints) return false;
  const FeatureParams& p = *params;
  if (p.sample_step == 0 || p.samples == 0 || p.samples > kFeatureMaxSamples) return false;
  if (p.size_frames == 0 || p.heading_rate_q16 == 0 || p.heading_rate_q16 > kRateOne) return false;
  if (history.size < p.samples || features.size < kFeatureCount) return false;
  return state->next_sample < p.samples && state->sample_countdown < p.sample_step;
}

bool FeatureJob::Run() const {
  if (!Validate()) return false;
  FeatureState& s = *state;
  const BodyFrame frame = read_body_frame(positions.data, tracking.data);
  s.restarted = 0;
  if (!body_accepts(*params, s, frame)) {
    s.accepted = 0;
    if (s.refused_in_row < UINT16_MAX) ++s.refused_in_row;
    // Held too long: the body is forgotten, the next accepted frame starts a new visitor.
    if (s.has_body && s.refused_in_row >= params->max_hold_frames) forget(*this);
    return true;
  }
  const bool new_body = !s.has_body;
  s.refused_in_row = 0;
  update_body(*params, frame, s);
  s.has_body = 1;
  s.accepted = 1;
  s.restarted = new_body ? 1 : 0;
  const size_t count = params->samples;
  if (new_body) {
    // The ring starts full of the body's first frame.
    const FeatureSample first = current_sample(s);
    for (size_t k = 0; k < count; ++k) history[k] = first;
    s.next_sample = 0;
    s.sample_countdown = 0;
    s.body_frames = 0;
  }
  if (s.body_frames < UINT32_MAX) ++s.body_frames;
  window_features(s, history.data, count, features.data);
  // The frame's sample enters after its features, so the oldest sample is always a past
  // frame; every sample_step-th frame of the body is kept.
  if (s.sample_countdown == 0) {
    history[s.next_sample] = current_sample(s);
    const size_t next = s.next_sample + 1u;
    s.next_sample = static_cast<uint16_t>(next == count ? 0 : next);
    s.sample_countdown = static_cast<uint16_t>(params->sample_step - 1);
  } else {
    --s.sample_countdown;
  }
  return true;
}

}  // namespace puppet::rt
