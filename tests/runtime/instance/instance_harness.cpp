#include "instance_harness.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "model/model_format.h"

namespace puppet::test {

Harness::Harness(const ModelBytes& model) : model_(model) {
  size_t bytes = 0;
  if (puppet_workspace_size(model.data(), model.size(), &bytes) != PUPPET_OK) {
    throw std::invalid_argument("the model does not open");
  }
  workspace_ = ModelBytes(bytes);
  if (puppet_instance_init(workspace_.data(), workspace_.size(), model.data(), model.size(),
                           &instance_) != PUPPET_OK) {
    throw std::invalid_argument("init refused the model");
  }
  puppet_instance_info(instance_, &info_);
  rotations_.assign(4 * std::size_t{info_.character_joints}, 0);
  pose_.rotations_q30 = rotations_.data();
  pose_.joint_capacity = info_.character_joints;
}

puppet_status Harness::step(const puppet_user_frame& frame) {
  return puppet_step(instance_, &frame, &pose_);
}

puppet_frame_trace Harness::trace() const {
  puppet_frame_trace t;
  puppet_trace(instance_, &t);
  return t;
}

double Harness::max_step_rad() const {
  model::ModelSettings s;
  std::memcpy(&s, section_bytes(model_, model::kSectionSettings), sizeof s);
  return std::ldexp(s.max_step_q28, -28);
}

std::int32_t Harness::max_step_mm() const {
  model::ModelSettings s;
  std::memcpy(&s, section_bytes(model_, model::kSectionSettings), sizeof s);
  return s.max_step_mm;
}

double angle_between_q30(const std::int32_t* a, const std::int32_t* b) {
  double dot = 0, na = 0, nb = 0;
  for (int i = 0; i < 4; ++i) {
    dot += double(a[i]) * b[i];
    na += double(a[i]) * a[i];
    nb += double(b[i]) * b[i];
  }
  const double c = std::fabs(dot) / std::sqrt(na * nb);
  return 2 * std::acos(c > 1 ? 1 : c);
}

std::uint64_t fnv1a(const void* bytes, std::size_t size, std::uint64_t hash) {
  const auto* p = static_cast<const std::uint8_t*>(bytes);
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= p[i];
    hash *= 0x100000001b3ull;
  }
  return hash;
}

std::uint64_t hash_step(const Harness& h, std::uint64_t hash) {
  const puppet_character_pose& p = h.pose();
  hash = fnv1a(h.rotations().data(), h.rotations().size() * 4, hash);
  hash = fnv1a(p.root_translation_mm, sizeof p.root_translation_mm, hash);
  hash = fnv1a(&p.class_index, sizeof p.class_index, hash);
  hash = fnv1a(&p.user_weight_q15, sizeof p.user_weight_q15, hash);
  const puppet_frame_trace t = h.trace();
  hash = fnv1a(t.regression_q28, 12 * t.joint_count, hash);
  return fnv1a(t.decision_values_q16, 4 * t.decision_value_count, hash);
}

}  // namespace puppet::test
