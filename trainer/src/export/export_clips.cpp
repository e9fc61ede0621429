// The class clips as quantised keyframes, the classes and the joints each owns, and the
// blend limits (models/FORMAT.md, sections 1, 5, 9, 10, 11). The rules, each a decision of
// the export's (docs/export.md):
//   - a clip loops when the step from its last key back to its first is no larger than
//     its largest step between neighbouring keys (with 1 degree to spare): it was made to
//     cycle; otherwise it plays once and holds its last key;
//   - a class owns the joints its clip turns more than kOwnedDegrees from their first key:
//     the animator keyed those parts for the class, so while it plays the clip moves them
//     and the regression does not;
//   - a clip keeps the fewest evenly spaced keys over its span whose interpolation (nlerp,
//     as the runtime samples) stays within kKeyToleranceDegrees of every original frame of
//     every joint and kKeyToleranceMm of the root: joints that move slowly cost the same
//     8 bytes per key as fast ones, so the key rate is the clip's largest cost;
//   - the blend limit per frame is twice the fastest turn of any joint between two frames
//     of the class and pair clips (at the model's 30 fps), at least kMinStepDegrees; the
//     root's limit the same with kMinStepMm.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "export/model_contents.h"
#include "export/quantise.h"
#include "training/project_data.h"

namespace puppet::trainer {
namespace {

constexpr double kDegree = 3.14159265358979323846 / 180;
constexpr double kOwnedDegrees = 5;
constexpr double kMinStepDegrees = 6;
constexpr double kMinStepMm = 10;
constexpr double kKeyToleranceDegrees = 0.5;
constexpr double kKeyToleranceMm = 2;

formats::Quat nlerp(const formats::Quat& a, formats::Quat b, double t) {
  if (formats::dot(a, b) < 0) b = {-b.w, -b.x, -b.y, -b.z};
  return formats::normalized(
      {a.w + (b.w - a.w) * t, a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t, a.z + (b.z - a.z) * t});
}

// The clip sampled at `keys` evenly spaced times over its span (frame positions
// i (N - 1) / (keys - 1)), each between its two neighbouring frames.
formats::Motion resample_keys(const formats::Motion& m, std::size_t keys) {
  formats::Motion out;
  out.name = m.name;
  out.joint_count = m.joint_count;
  const std::size_t n = m.frame_count();
  out.fps = m.fps * static_cast<double>(keys - 1) / static_cast<double>(n - 1);
  for (std::size_t i = 0; i < keys; ++i) {
    const double at =
        static_cast<double>(i) * static_cast<double>(n - 1) / static_cast<double>(keys - 1);
    const std::size_t f = std::min(static_cast<std::size_t>(at), n - 2);
    const double t = at - static_cast<double>(f);
    for (std::size_t j = 0; j < m.joint_count; ++j) {
      out.rotations.push_back(formats::slerp(m.rotation(f, j), m.rotation(f + 1, j), t));
      out.translations.push_back(m.translation(f, j) +
                                 (m.translation(f + 1, j) - m.translation(f, j)) * t);
    }
  }
  return out;
}

// How far the keys, sampled as the runtime samples them, stray from the clip's frames.
bool keys_follow(const formats::Motion& m, const formats::Motion& keys) {
  const std::size_t n = m.frame_count(), k = keys.frame_count();
  for (std::size_t f = 0; f < n; ++f) {
    const double at =
        static_cast<double>(f) * static_cast<double>(k - 1) / static_cast<double>(n - 1);
    const std::size_t i = std::min(static_cast<std::size_t>(at), k - 2);
    const double t = at - static_cast<double>(i);
    for (std::size_t j = 0; j < m.joint_count; ++j) {
      const formats::Quat q = nlerp(keys.rotation(i, j), keys.rotation(i + 1, j), t);
      if (formats::angle_between(q, m.rotation(f, j)) > kKeyToleranceDegrees * kDegree)
        return false;
    }
    const formats::Vec3 root =
        keys.translation(i, 0) + (keys.translation(i + 1, 0) - keys.translation(i, 0)) * t;
    if (formats::norm(root - m.translation(f, 0)) > kKeyToleranceMm) return false;
  }
  return true;
}

// The clip with the fewest keys that still follow it (itself when none fewer do).
formats::Motion fewest_keys(const formats::Motion& m) {
  const std::size_t n = m.frame_count();
  for (std::size_t keys = 2; keys < n; ++keys) {
    formats::Motion candidate = resample_keys(m, keys);
    if (keys_follow(m, candidate)) return candidate;
  }
  return m;
}

struct Speeds {
  double rad_per_frame = 0;
  double mm_per_frame = 0;
};

// The fastest joint turn and root move between neighbouring frames, per model frame.
void measure_speeds(const formats::Motion& m, Speeds& s) {
  const double per_model_frame = m.fps / kModelFps;
  for (std::size_t f = 1; f < m.frame_count(); ++f) {
    for (std::size_t j = 0; j < m.joint_count; ++j) {
      const double a = formats::angle_between(m.rotation(f - 1, j), m.rotation(f, j));
      s.rad_per_frame = std::max(s.rad_per_frame, a * per_model_frame);
    }
    const double d = formats::norm(m.translation(f, 0) - m.translation(f - 1, 0));
    s.mm_per_frame = std::max(s.mm_per_frame, d * per_model_frame);
  }
}

bool cycles(const formats::Motion& m) {
  const std::size_t n = m.frame_count();
  if (n < 3) return false;
  double largest_step = 0, wrap = 0;
  for (std::size_t j = 0; j < m.joint_count; ++j) {
    for (std::size_t f = 1; f < n; ++f) {
      largest_step =
          std::max(largest_step, formats::angle_between(m.rotation(f - 1, j), m.rotation(f, j)));
    }
    wrap = std::max(wrap, formats::angle_between(m.rotation(n - 1, j), m.rotation(0, j)));
  }
  return wrap <= largest_step + kDegree;
}

void append(std::vector<std::uint8_t>& out, const void* data, std::size_t bytes) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  out.insert(out.end(), p, p + bytes);
}

// Appends the clip to the table and data; returns its index.
std::uint16_t add_clip(const formats::Motion& clip, const std::string& name, ModelContents& out) {
  if (clip.frame_count() == 0 || clip.frame_count() > 0xFFFF) {
    throw std::invalid_argument("clip " + name + ": " + std::to_string(clip.frame_count()) +
                                " frames; a model holds 1 to 65535");
  }
  const bool loop = cycles(clip);
  const formats::Motion m = clip.frame_count() > 2 ? fewest_keys(clip) : clip;
  rt::ClipHeaderRecord header{};
  header.frame_count = static_cast<std::uint16_t>(m.frame_count());
  header.joint_count = out.settings.character_joints;
  header.fps = to_fixed(m.fps, 16, "clip " + name + " frame rate");
  header.flags = loop ? rt::kClipLoop : 0;
  rt::model::ClipEntry entry{};
  entry.offset = static_cast<std::uint32_t>(out.clip_data.size());
  entry.name = out.strings.add(name);
  append(out.clip_data, &header, sizeof header);
  for (std::size_t f = 0; f < m.frame_count(); ++f) {
    for (std::size_t j = 0; j < m.joint_count; ++j) {
      const rt::ClipKeyRecord key = to_clip_key(m.rotation(f, j));
      append(out.clip_data, &key, sizeof key);
    }
  }
  for (std::size_t f = 0; f < m.frame_count(); ++f) {
    const rt::Vec3Mm root = to_mm(m.translation(f, 0), "clip " + name + " root translation");
    append(out.clip_data, &root, sizeof root);
  }
  entry.size = static_cast<std::uint32_t>(out.clip_data.size()) - entry.offset;
  out.clip_table.push_back(entry);
  char rate[32];
  std::snprintf(rate, sizeof rate, "%.2f", m.fps);
  out.notes.push_back("clip " + name + ": " + std::to_string(clip.frame_count()) + " frames -> " +
                      std::to_string(m.frame_count()) + " keys at " + rate + " fps (within " +
                      std::to_string(kKeyToleranceDegrees).substr(0, 3) + " deg), " +
                      std::to_string(entry.size) + " bytes, " +
                      (loop ? "loops" : "plays once and holds its last key"));
  return static_cast<std::uint16_t>(out.clip_table.size() - 1);
}

void add_owned(const formats::Motion& m, std::size_t words, std::uint32_t* mask) {
  for (std::size_t j = 0; j < m.joint_count; ++j) {
    double reach = 0;
    for (std::size_t f = 1; f < m.frame_count(); ++f) {
      reach = std::max(reach, formats::angle_between(m.rotation(0, j), m.rotation(f, j)));
    }
    if (reach > kOwnedDegrees * kDegree && (j >> 5) < words) mask[j >> 5] |= 1u << (j & 31);
  }
}

}  // namespace

void add_clips(const FitResult& fit, const formats::Project& project, ModelContents& out) {
  const std::size_t joints = out.settings.character_joints;
  const std::size_t words = (joints + 31) / 32;
  Speeds speeds;
  for (const PairMotion& p : fit.data.pairs) measure_speeds(p.character, speeds);

  std::vector<std::string> clip_refs;  // one clip per distinct reference
  out.owned.assign(fit.class_names.size() * words, 0);
  for (std::size_t k = 0; k < fit.class_names.size(); ++k) {
    const formats::ProjectClass* cls = project.find_class(fit.class_names[k]);
    if (!cls) throw std::logic_error("class " + fit.class_names[k] + " is not in the project");
    rt::model::ModelClass record{};
    record.name = out.strings.add(fit.class_names[k]);
    record.clip = rt::model::kNoClip;
    record.flags = static_cast<int>(k) == fit.idle_class ? rt::model::kClassIdle : 0;
    if (cls->clip) {
      const formats::Motion m = load_character_clip(project, fit.data.character, *cls->clip);
      const std::string ref = cls->clip->as_written();
      const auto found = std::find(clip_refs.begin(), clip_refs.end(), ref);
      if (found != clip_refs.end()) {
        record.clip = static_cast<std::uint16_t>(found - clip_refs.begin());
      } else {
        record.clip = add_clip(m, cls->clip->clip.empty() ? ref : cls->clip->clip, out);
        clip_refs.push_back(ref);
      }
      measure_speeds(m, speeds);
      add_owned(m, words, out.owned.data() + k * words);
    }
    out.classes.push_back(record);
  }

  const double step = std::max(2 * speeds.rad_per_frame, kMinStepDegrees * kDegree);
  out.settings.max_step_q28 =
      to_fixed(std::min(step, 3.14159265358979323846 - 1e-6), 28, "blend limit");
  out.settings.max_step_mm =
      to_fixed(std::max(2 * speeds.mm_per_frame, kMinStepMm), 0, "root blend limit");
  out.notes.push_back("blend limit " + std::to_string(step / kDegree) + " deg and " +
                      std::to_string(out.settings.max_step_mm) + " mm per frame");
}

}  // namespace puppet::trainer
