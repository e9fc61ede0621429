#include "classify/augment.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "model/joint_sets.h"
#include "skeleton/resample_frames.h"

namespace puppet::trainer {

namespace {

namespace kv1 = formats::kv1;

int mirror_label(int label, const std::vector<int>& mirror_class) {
  if (label < 0 || mirror_class.empty()) return label;
  return mirror_class.at(static_cast<std::size_t>(label));
}

LabelledSequence copy_of(const LabelledSequence& s, const char* what) {
  LabelledSequence out;
  out.label = s.label;
  out.subject = s.subject;
  out.source = s.source + " (" + what + ")";
  out.origin = s.origin;
  return out;
}

}  // namespace

formats::UserFrame mirrored_frame(const formats::UserFrame& frame) {
  const std::vector<int>& mirror = formats::kinect_v1().mirror;
  if (frame.position_mm.size() != mirror.size() || frame.state.size() != mirror.size()) {
    throw std::invalid_argument("mirror: the frame is not a Kinect v1 frame");
  }
  formats::UserFrame out = frame;
  for (std::size_t j = 0; j < mirror.size(); ++j) {
    const auto from = static_cast<std::size_t>(mirror[j]);
    out.position_mm[j] = frame.position_mm[from];
    out.position_mm[j].x = -frame.position_mm[from].x;
    out.state[j] = frame.state[from];
  }
  return out;
}

LabelledSequence mirrored_sequence(const LabelledSequence& s,
                                   const std::vector<int>& mirror_class) {
  LabelledSequence out = copy_of(s, "mirrored");
  out.label = mirror_label(s.label, mirror_class);
  out.frames.reserve(s.frames.size());
  for (const formats::UserFrame& f : s.frames) out.frames.push_back(mirrored_frame(f));
  for (int label : s.frame_labels) out.frame_labels.push_back(mirror_label(label, mirror_class));
  return out;
}

LabelledSequence tempo_sequence(const LabelledSequence& s, double speed, double fps) {
  if (!(speed > 0) || !std::isfinite(speed)) {
    throw std::invalid_argument("tempo: the speed factor must be positive");
  }
  LabelledSequence out = copy_of(s, "tempo");
  if (s.frames.empty()) return out;
  // The same frames at times compressed about the first, then back to the model rate.
  std::vector<formats::UserFrame> timed = s.frames;
  const double t0 = s.frames.front().time_s;
  for (formats::UserFrame& f : timed) f.time_s = t0 + (f.time_s - t0) / speed;
  ResampleOptions options;
  options.fps = fps;
  options.max_gap_s = 0.5 / std::max(speed, 1.0);  // a gap keeps its length in the original
  out.frames = resample_frames(timed, options);
  if (!s.frame_labels.empty()) {
    // Each frame takes the label of the original frame nearest its time.
    for (std::size_t k = 0; k < out.frames.size(); ++k) {
      const double source_t = t0 + (out.frames[k].time_s - t0) * speed;
      auto it =
          std::lower_bound(s.frames.begin(), s.frames.end(), source_t,
                           [](const formats::UserFrame& f, double t) { return f.time_s < t; });
      std::size_t i = static_cast<std::size_t>(it - s.frames.begin());
      if (i == s.frames.size() ||
          (i > 0 && source_t - s.frames[i - 1].time_s < s.frames[i].time_s - source_t)) {
        i = i == 0 ? 0 : i - 1;
      }
      out.frame_labels.push_back(s.frame_labels[std::min(i, s.frames.size() - 1)]);
    }
  }
  return out;
}

LabelledSequence scaled_sequence(const LabelledSequence& s, double factor) {
  LabelledSequence out = copy_of(s, "size");
  out.frames = s.frames;
  out.frame_labels = s.frame_labels;
  // The floor point below the hips of the first frame that has them; y = the lowest ankle.
  formats::Vec3 anchor{0, 0, 0};
  for (const formats::UserFrame& f : s.frames) {
    const auto tracked = [&](int j) {
      return f.state[static_cast<std::size_t>(j)] != formats::TrackingState::NotTracked;
    };
    if (!tracked(kv1::HipLeft) || !tracked(kv1::HipRight)) continue;
    const formats::Vec3& l = f.position_mm[static_cast<std::size_t>(kv1::HipLeft)];
    const formats::Vec3& r = f.position_mm[static_cast<std::size_t>(kv1::HipRight)];
    anchor = {(l.x + r.x) / 2, std::min(l.y, r.y), (l.z + r.z) / 2};
    for (int ankle : {kv1::AnkleLeft, kv1::AnkleRight}) {
      if (tracked(ankle))
        anchor.y = std::min(anchor.y, f.position_mm[static_cast<std::size_t>(ankle)].y);
    }
    break;
  }
  for (formats::UserFrame& f : out.frames) {
    for (std::size_t j = 0; j < f.position_mm.size(); ++j) {
      if (f.state[j] == formats::TrackingState::NotTracked) continue;
      formats::Vec3& p = f.position_mm[j];
      p = {anchor.x + factor * (p.x - anchor.x), anchor.y + factor * (p.y - anchor.y),
           anchor.z + factor * (p.z - anchor.z)};
    }
  }
  return out;
}

LabelledSequence tilted_sequence(const LabelledSequence& s, double degrees) {
  LabelledSequence out = copy_of(s, "tilt");
  out.frames = s.frames;
  out.frame_labels = s.frame_labels;
  const double a = degrees * 3.14159265358979323846 / 180;
  const double c = std::cos(a), sn = std::sin(a);
  for (formats::UserFrame& f : out.frames) {
    for (std::size_t j = 0; j < f.position_mm.size(); ++j) {
      if (f.state[j] == formats::TrackingState::NotTracked) continue;
      formats::Vec3& p = f.position_mm[j];
      // A sensor pitched down by a sees the world turned up by a about its x axis.
      p = {p.x, c * p.y + sn * p.z, -sn * p.y + c * p.z};
    }
  }
  return out;
}

LabelledSequence amplitude_sequence(const LabelledSequence& s, double factor) {
  LabelledSequence out = copy_of(s, "amplitude");
  out.frames = s.frames;
  out.frame_labels = s.frame_labels;
  const std::size_t joints = formats::kinect_v1().size();
  const auto hl = static_cast<std::size_t>(kv1::HipLeft);
  const auto hr = static_cast<std::size_t>(kv1::HipRight);
  auto root = [&](const formats::UserFrame& f) {
    const formats::Vec3& l = f.position_mm[hl];
    const formats::Vec3& r = f.position_mm[hr];
    return formats::Vec3{(l.x + r.x) / 2, (l.y + r.y) / 2, (l.z + r.z) / 2};
  };
  auto has_root = [&](const formats::UserFrame& f) {
    return f.state[hl] != formats::TrackingState::NotTracked &&
           f.state[hr] != formats::TrackingState::NotTracked;
  };
  // The mean pose about the hips, per joint, over the frames that have the joint.
  std::vector<formats::Vec3> mean(joints, formats::Vec3{0, 0, 0});
  std::vector<double> count(joints, 0);
  for (const formats::UserFrame& f : s.frames) {
    if (f.position_mm.size() != joints || !has_root(f)) continue;
    const formats::Vec3 r = root(f);
    for (std::size_t j = 0; j < joints; ++j) {
      if (f.state[j] == formats::TrackingState::NotTracked) continue;
      const formats::Vec3& p = f.position_mm[j];
      mean[j] = {mean[j].x + p.x - r.x, mean[j].y + p.y - r.y, mean[j].z + p.z - r.z};
      count[j] += 1;
    }
  }
  for (std::size_t j = 0; j < joints; ++j) {
    if (count[j] > 0) mean[j] = {mean[j].x / count[j], mean[j].y / count[j], mean[j].z / count[j]};
  }
  for (formats::UserFrame& f : out.frames) {
    if (f.position_mm.size() != joints || !has_root(f)) continue;
    const formats::Vec3 r = root(f);
    for (std::size_t j = 0; j < joints; ++j) {
      if (f.state[j] == formats::TrackingState::NotTracked || j == hl || j == hr) continue;
      formats::Vec3& p = f.position_mm[j];
      const formats::Vec3& m = mean[j];
      p = {r.x + m.x + factor * (p.x - r.x - m.x), r.y + m.y + factor * (p.y - r.y - m.y),
           r.z + m.z + factor * (p.z - r.z - m.z)};
    }
  }
  return out;
}

LabelledSequence noisy_sequence(const LabelledSequence& s, double sigma_mm, unsigned seed) {
  LabelledSequence out = copy_of(s, "noise");
  out.frames = s.frames;
  out.frame_labels = s.frame_labels;
  std::mt19937 rng(seed);
  // mt19937's specified output, Box-Muller by hand: the same copies on every platform.
  auto uniform = [&] { return (static_cast<double>(rng()) + 0.5) / 4294967296.0; };
  auto gaussian = [&] {
    return std::sqrt(-2 * std::log(uniform())) * std::cos(2 * 3.14159265358979323846 * uniform());
  };
  constexpr double kDropRate = 0.01;
  constexpr std::size_t kDropFrames = 5;
  std::vector<std::size_t> dropped;  // per joint, frames it stays lost
  for (formats::UserFrame& f : out.frames) {
    dropped.resize(f.position_mm.size(), 0);
    for (std::size_t j = 0; j < f.position_mm.size(); ++j) {
      if (f.state[j] == formats::TrackingState::NotTracked) continue;
      if (dropped[j] == 0 && uniform() < kDropRate) dropped[j] = kDropFrames;
      if (dropped[j] > 0) {
        --dropped[j];
        f.state[j] = formats::TrackingState::NotTracked;
        f.position_mm[j] = {0, 0, 0};  // as the importers leave a joint with no position
        continue;
      }
      formats::Vec3& p = f.position_mm[j];
      p = {p.x + sigma_mm * gaussian(), p.y + sigma_mm * gaussian(), p.z + sigma_mm * gaussian()};
    }
  }
  return out;
}

std::vector<LabelledSequence> augment_sequences(const std::vector<LabelledSequence>& sequences,
                                                const AugmentSettings& settings,
                                                const std::vector<int>& mirror_class) {
  std::vector<LabelledSequence> out = sequences;
  for (std::size_t i = 0; i < out.size(); ++i) out[i].origin = -1;
  if (!settings.any()) return out;
  std::vector<LabelledSequence> bases = out;
  for (std::size_t i = 0; i < bases.size(); ++i) bases[i].origin = static_cast<int>(i);
  if (settings.mirror || settings.mirror_paired) {
    for (std::size_t i = 0; i < sequences.size(); ++i) {
      const int label = sequences[i].label;
      const bool paired = label >= 0 && mirror_label(label, mirror_class) != label;
      if (settings.mirror || paired) bases.push_back(mirrored_sequence(bases[i], mirror_class));
    }
    out.insert(out.end(), bases.begin() + static_cast<std::ptrdiff_t>(sequences.size()),
               bases.end());
  }
  for (const LabelledSequence& b : bases) {
    for (double f : settings.tempo) {
      if (f != 1) out.push_back(tempo_sequence(b, f));
    }
    for (double f : settings.size) {
      if (f != 1) out.push_back(scaled_sequence(b, f));
    }
    for (double d : settings.tilt_deg) {
      if (d != 0) out.push_back(tilted_sequence(b, d));
    }
    for (double f : settings.amplitude) {
      if (f != 1) out.push_back(amplitude_sequence(b, f));
    }
    for (double mm : settings.noise_mm) {
      if (mm > 0)
        out.push_back(noisy_sequence(b, mm, settings.seed + static_cast<unsigned>(out.size())));
    }
  }
  return out;
}

}  // namespace puppet::trainer
