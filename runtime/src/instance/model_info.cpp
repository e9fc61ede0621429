#include "instance/model_info.h"

#include <string.h>

#include "container/open_container.h"
#include "instance/workspace_layout.h"
#include "model/open_model.h"
#include "model/section_specs.h"

namespace puppet::rt {
namespace {

void start(puppet_model_info* info) {
  memset(info, 0, sizeof *info);
  info->runtime_major = model::kFormatMajor;
  info->runtime_minor = model::kFormatMinor;
}

void copy_message(const model::Problem& problem, puppet_model_info* info) {
  memcpy(info->message, problem.text, sizeof info->message);
  info->message[sizeof info->message - 1] = '\0';
}

}  // namespace

void fill_model_info(const model::ModelView& m, puppet_model_info* info) {
  start(info);
  info->format_major = m.header->version_major;
  info->format_minor = m.header->version_minor;
  info->model_bytes = m.header->total_size;
  info->workspace_bytes = plan_workspace(m).total;
  info->sections = m.header->section_count;
  info->character_joints = static_cast<uint16_t>(m.joint_count);
  info->classes = static_cast<uint16_t>(m.class_count);
  info->clips = static_cast<uint16_t>(m.clip_count);
  info->channels = static_cast<uint16_t>(m.regression.size);
  info->mirror = (m.settings->flags & model::kSettingsMirror) != 0;
  info->crossfade_frames = m.settings->crossfade_frames;
  info->ease_frames = m.settings->ease_frames;
  info->max_step_q28 = m.settings->max_step_q28;
  info->max_step_mm = m.settings->max_step_mm;
  model::Problem ok;
  ok.add("ok");
  copy_message(ok, info);
}

void fill_refused_info(const void* bytes, size_t size, const model::Problem& problem,
                       puppet_model_info* info) {
  start(info);
  const container::HeaderSummary h =
      container::read_header_summary(model::model_container(), bytes, size);
  info->format_major = h.major;
  info->format_minor = h.minor;
  info->model_bytes = h.total_size;
  info->sections = h.sections;
  copy_message(problem, info);
}

}  // namespace puppet::rt
