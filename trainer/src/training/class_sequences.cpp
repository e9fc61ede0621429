#include "training/class_sequences.h"

#include <algorithm>
#include <cmath>

#include "skeleton/resample_frames.h"

namespace puppet::trainer {

std::vector<LabelledSequence> class_sequences(const std::vector<ExampleMotion>& examples,
                                              const SequenceOptions& options) {
  ResampleOptions resample;
  resample.fps = options.fps;
  const auto warmup = static_cast<std::size_t>(std::lround(options.warmup_s * options.fps));
  std::vector<LabelledSequence> out;
  out.reserve(examples.size());
  for (const ExampleMotion& e : examples) {
    const std::vector<formats::UserFrame> frames = resample_frames(e.motion.frames, resample);
    const FrameSpan span = resampled_span(e.motion.frames, e.first, e.last, resample);
    const std::size_t begin = span.first > warmup ? span.first - warmup : 0;
    const std::size_t end = std::min(span.last, frames.size() - 1);
    LabelledSequence s;
    s.label = e.class_index;
    s.subject = e.subject;
    s.source = e.source;
    s.frames.assign(frames.begin() + static_cast<std::ptrdiff_t>(begin),
                    frames.begin() + static_cast<std::ptrdiff_t>(end) + 1);
    if (begin < span.first) {
      s.frame_labels.assign(s.frames.size(), e.class_index);
      std::fill(s.frame_labels.begin(),
                s.frame_labels.begin() + static_cast<std::ptrdiff_t>(span.first - begin), -1);
    }
    out.push_back(std::move(s));
  }
  return out;
}

}  // namespace puppet::trainer
