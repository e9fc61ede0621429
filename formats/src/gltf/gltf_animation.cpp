#include "gltf/gltf_animation.h"

#include <cmath>

#include "core/error.h"
#include "core/text.h"
#include "gltf/gltf_accessors.h"
#include "gltf/gltf_sampling.h"

namespace puppet::formats::gltf_detail {

namespace {

struct NodeTracks {
  int translation = -1;  // index into the animation's track lists
  int rotation = -1;
};

Interpolation interpolation_of(const GltfDocument& doc, const std::string& at,
                               const std::string& name) {
  if (name == "LINEAR" || name.empty()) return Interpolation::Linear;
  if (name == "STEP") return Interpolation::Step;
  if (name == "CUBICSPLINE") return Interpolation::CubicSpline;
  doc.fail(at + ".interpolation", "unknown interpolation '" + name + "'");
}

// The sampler's key times and raw output numbers, with counts and order checked.
struct SamplerData {
  Interpolation mode;
  std::vector<double> times;
  AccessorData output;
};

SamplerData read_sampler(const GltfDocument& doc, const tinygltf::Animation& anim,
                         const std::string& anim_at, int index, bool rotation) {
  const std::string at = anim_at + "." + element("samplers", static_cast<std::size_t>(index));
  const tinygltf::AnimationSampler& s = anim.samplers[static_cast<std::size_t>(index)];
  SamplerData out;
  out.mode = interpolation_of(doc, at, s.interpolation);
  AccessorData input = read_accessor(doc, s.input, {TINYGLTF_TYPE_SCALAR}, at + ".input");
  out.times = std::move(input.values);
  for (std::size_t k = 0; k < out.times.size(); ++k) {
    double t = out.times[k];
    if (k == 0 && t < 0)
      doc.fail(at + ".input", "first key time " + std::to_string(t) + " is negative");
    if (k > 0 && !(t > out.times[k - 1])) {
      doc.fail(at + ".input", "key " + std::to_string(k) + " time " + std::to_string(t) +
                                  " is not after the previous key's " +
                                  std::to_string(out.times[k - 1]));
    }
    if (t > kMaxClipSeconds) {
      doc.fail(at + ".input", "key time " + std::to_string(t) + " s is beyond the " +
                                  std::to_string(static_cast<int>(kMaxClipSeconds)) + " s limit");
    }
  }
  AccessorSpec spec{rotation ? TINYGLTF_TYPE_VEC4 : TINYGLTF_TYPE_VEC3, rotation};
  out.output = read_accessor(doc, s.output, spec, at + ".output");
  const std::size_t per_key = out.mode == Interpolation::CubicSpline ? 3 : 1;
  if (out.output.count != out.times.size() * per_key) {
    doc.fail(at, "output has " + std::to_string(out.output.count) + " elements for " +
                     std::to_string(out.times.size()) + " keys (" + std::to_string(per_key) +
                     " per key expected)");
  }
  return out;
}

Track<Vec3> translation_track(const GltfDocument& doc, SamplerData data, double to_mm,
                              const std::string& at) {
  Track<Vec3> track{data.mode, std::move(data.times), {}};
  const std::vector<double>& v = data.output.values;
  for (std::size_t e = 0; e < data.output.count; ++e) {
    Vec3 p = Vec3{v[3 * e], v[3 * e + 1], v[3 * e + 2]} * to_mm;
    if (!(std::fabs(p.x) <= kMaxMagnitude && std::fabs(p.y) <= kMaxMagnitude &&
          std::fabs(p.z) <= kMaxMagnitude)) {
      doc.fail(at, "translation key " + std::to_string(e) + " out of range in millimetres");
    }
    track.values.push_back(p);
  }
  return track;
}

Track<Quat> rotation_track(const GltfDocument& doc, SamplerData data, const std::string& at) {
  const bool cubic = data.mode == Interpolation::CubicSpline;
  Track<Quat> track{data.mode, std::move(data.times), {}};
  const std::vector<double>& v = data.output.values;
  for (std::size_t e = 0; e < data.output.count; ++e) {
    Quat q{v[4 * e + 3], v[4 * e], v[4 * e + 1], v[4 * e + 2]};  // glTF stores x, y, z, w
    bool is_value = !cubic || e % 3 == 1;                        // tangents may be anything
    if (is_value) {
      if (!(std::sqrt(dot(q, q)) > 1e-6)) {
        doc.fail(at, "rotation key " + std::to_string(e) + " is not a unit quaternion");
      }
      if (!cubic) q = normalized(q);
    }
    track.values.push_back(q);
  }
  return track;
}

Motion read_animation(const GltfDocument& doc, const SkeletonPlan& plan, const GltfOptions& options,
                      std::size_t index) {
  const std::string at = element("animations", index);
  const tinygltf::Animation& anim = doc.model.animations[index];
  std::vector<NodeTracks> by_node(doc.model.nodes.size());
  std::vector<Track<Vec3>> translations;
  std::vector<Track<Quat>> rotations;
  double end = 0;

  for (std::size_t c = 0; c < anim.channels.size(); ++c) {
    const std::string cat = at + "." + element("channels", c);
    const tinygltf::AnimationChannel& ch = anim.channels[c];
    if (ch.sampler < 0 || static_cast<std::size_t>(ch.sampler) >= anim.samplers.size()) {
      doc.fail(cat + ".sampler", "sampler " + std::to_string(ch.sampler) + " out of range (" +
                                     std::to_string(anim.samplers.size()) + " samplers)");
    }
    if (ch.target_node == -1) continue;  // an extension's target, not a node
    if (ch.target_node < 0 || static_cast<std::size_t>(ch.target_node) >= doc.model.nodes.size()) {
      doc.fail(cat + ".target.node", "node " + std::to_string(ch.target_node) + " out of range");
    }
    const bool is_t = ch.target_path == "translation";
    const bool is_r = ch.target_path == "rotation";
    if (!is_t && !is_r) {
      if (ch.target_path == "scale" || ch.target_path == "weights") continue;  // not rigid motion
      doc.fail(cat + ".target.path", "unknown path '" + ch.target_path + "'");
    }
    NodeTracks& slot = by_node[static_cast<std::size_t>(ch.target_node)];
    int& track_index = is_t ? slot.translation : slot.rotation;
    if (track_index >= 0)
      doc.fail(cat, "a second " + ch.target_path + " channel for the same node");
    if (!plan.relevant[static_cast<std::size_t>(ch.target_node)]) {
      track_index = -2;  // seen (for the duplicate check), but it moves no joint
      continue;
    }
    SamplerData data = read_sampler(doc, anim, at, ch.sampler, is_r);
    end = std::max(end, data.times.back());
    if (is_t) {
      track_index = static_cast<int>(translations.size());
      translations.push_back(translation_track(
          doc, std::move(data), plan.unit_to_mm[static_cast<std::size_t>(ch.target_node)], cat));
    } else {
      track_index = static_cast<int>(rotations.size());
      rotations.push_back(rotation_track(doc, std::move(data), cat));
    }
  }

  const std::size_t joints = plan.skeleton.size();
  const std::size_t frames = static_cast<std::size_t>(std::lround(end * options.sample_fps)) + 1;
  if (frames > kMaxClipSamples / joints) {
    doc.fail(at, "too long to resample: " + std::to_string(frames) + " frames of " +
                     std::to_string(joints) + " joints");
  }
  Motion motion;
  motion.name = anim.name.empty() ? "animation" + std::to_string(index) : anim.name;
  motion.fps = options.sample_fps;
  motion.joint_count = joints;
  motion.rotations.resize(frames * joints);
  motion.translations.resize(frames * joints);
  std::vector<RigidPose> pose = plan.node_rest;
  for (std::size_t f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) / options.sample_fps;
    for (std::size_t n = 0; n < by_node.size(); ++n) {
      if (by_node[n].translation >= 0) {
        pose[n].translation =
            sample(translations[static_cast<std::size_t>(by_node[n].translation)], t);
      }
      if (by_node[n].rotation >= 0) {
        pose[n].rotation = sample(rotations[static_cast<std::size_t>(by_node[n].rotation)], t);
      }
    }
    for (std::size_t j = 0; j < joints; ++j) {
      RigidPose local = compose_chain(plan.chain[j], pose);
      motion.rotation(f, j) = local.rotation;
      motion.translation(f, j) = local.translation;
    }
  }
  return motion;
}

}  // namespace

std::vector<Motion> read_animations(const GltfDocument& doc, const SkeletonPlan& plan,
                                    const GltfOptions& options) {
  if (!(options.sample_fps > 0 && options.sample_fps <= 1000)) {
    throw FormatError(Location::whole(doc.path), "sample_fps must lie in (0, 1000]");
  }
  std::vector<Motion> clips;
  for (std::size_t i = 0; i < doc.model.animations.size(); ++i) {
    clips.push_back(read_animation(doc, plan, options, i));
  }
  return clips;
}

}  // namespace puppet::formats::gltf_detail
