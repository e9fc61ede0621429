#include "export/check_export.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fit/user_angles.h"
#include "model/joint_sets.h"
#include "puppet/puppet.h"

namespace puppet::trainer {
namespace {

constexpr double kRadToDeg = 180 / 3.14159265358979323846;

// The frame as the runtime receives it: positions rounded to whole mm, every joint tracked
// (both paths must read the same positions; tracking only decides trust, which is not
// compared), mirrored first when the model mirrors, so that the runtime's own mirror gives
// back the anatomical frame the trainer fitted on.
puppet_user_frame runtime_frame(const formats::UserFrame& rounded, bool mirror) {
  const formats::JointSet& kv1 = formats::kinect_v1();
  puppet_user_frame f{};
  for (std::size_t j = 0; j < 20; ++j) {
    const std::size_t to = mirror ? static_cast<std::size_t>(kv1.mirror[j]) : j;
    const formats::Vec3& p = rounded.position_mm[j];
    f.position_mm[to][0] = static_cast<std::int32_t>(mirror ? -p.x : p.x);
    f.position_mm[to][1] = static_cast<std::int32_t>(p.y);
    f.position_mm[to][2] = static_cast<std::int32_t>(p.z);
    f.tracking[to] = PUPPET_TRACKED;
  }
  f.user_present = 1;
  return f;
}

formats::UserFrame rounded_frame(const formats::UserFrame& frame) {
  formats::UserFrame r = frame;
  for (formats::Vec3& p : r.position_mm) {
    // Within the runtime's plausible range (20 m); farther values are not user frames.
    p = {std::round(std::clamp(p.x, -20000.0, 20000.0)),
         std::round(std::clamp(p.y, -20000.0, 20000.0)),
         std::round(std::clamp(p.z, -20000.0, 20000.0))};
  }
  return r;
}

struct Runner {
  const FitResult& fit;
  bool mirror;
  puppet_instance* instance;
  std::vector<std::int32_t> rotations;
  ExportCheck& check;
  std::vector<const FittedChannel*> stored;  // the channels the model holds, check order

  void run(const formats::Recording& recording) {
    if (recording.joints.size() != 20) return;  // not a Kinect v1 recording: nothing fitted on it
    puppet_reset(instance);
    ++check.sequences;
    puppet_character_pose pose{};
    pose.rotations_q30 = rotations.data();
    pose.joint_capacity = static_cast<std::uint32_t>(rotations.size() / 4);
    for (const formats::UserFrame& frame : recording.frames) {
      const formats::UserFrame rounded = rounded_frame(frame);
      const puppet_user_frame input = runtime_frame(rounded, mirror);
      if (puppet_step(instance, &input, &pose) != PUPPET_OK) {
        throw std::logic_error("the runtime refused a frame of its own export");
      }
      puppet_frame_trace trace;
      puppet_trace(instance, &trace);
      const UserChannels channels = user_channels(rounded);
      for (std::size_t i = 0; i < stored.size(); ++i) {
        const FittedChannel& c = *stored[i];
        const double expected = evaluate(c.fit, channels[static_cast<std::size_t>(c.user_channel)]);
        const std::int32_t got =
            trace.regression_q28[3 * static_cast<std::size_t>(c.character_joint) +
                                 static_cast<std::size_t>(c.axis)];
        const double error = std::fabs(std::ldexp(got, -28) - expected) * kRadToDeg;
        if (error > check.channels[i].worst_deg) {
          check.channels[i].worst_deg = error;
          check.channels[i].worst_frame = check.frames;
        }
      }
      ++check.frames;
    }
  }
};

}  // namespace

double ExportCheck::worst_deg() const {
  double w = 0;
  for (const ChannelCheck& c : channels) w = std::max(w, c.worst_deg);
  return w;
}

ExportCheck check_export(const ModelBytes& model, const FitResult& fit,
                         const formats::Project& project) {
  size_t workspace_bytes = 0;
  puppet_status status = puppet_workspace_size(model.data(), model.size(), &workspace_bytes);
  if (status != PUPPET_OK) {
    puppet_model_info info;
    puppet_model_check(model.data(), model.size(), &info);
    throw std::invalid_argument(std::string("the runtime refuses the exported model: ") +
                                info.message);
  }
  std::vector<std::uint64_t> workspace((workspace_bytes + 7) / 8);
  puppet_instance* instance = nullptr;
  status = puppet_instance_init(workspace.data(), workspace_bytes, model.data(), model.size(),
                                &instance);
  if (status != PUPPET_OK) {
    throw std::invalid_argument(std::string("the runtime cannot run the exported model: ") +
                                puppet_status_message(status));
  }
  puppet_model_info info;
  puppet_instance_info(instance, &info);

  ExportCheck check;
  Runner runner{fit,      project.user.mirror,
                instance, std::vector<std::int32_t>(4 * std::size_t{info.character_joints}),
                check,    {}};
  if (fit.regression) {
    for (const FittedChannel& c : fit.regression->channels) {
      if (c.fit.form == FitForm::None) continue;
      runner.stored.push_back(&c);
      check.channels.push_back({c.name, 0, 0});
    }
  }
  for (const PairMotion& p : fit.data.pairs) runner.run(p.user);
  for (const ExampleMotion& e : fit.data.examples) runner.run(e.motion);
  return check;
}

}  // namespace puppet::trainer
