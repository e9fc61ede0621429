// An instance of a model on a workspace of exactly the size asked for, with the pose and
// trace it gives after each step. Catch-free: the tests assert on what it returns.
#pragma once

#include <cstdint>
#include <vector>

#include "puppet/puppet.h"
#include "tiny_model.h"

namespace puppet::test {

class Harness {
 public:
  explicit Harness(const ModelBytes& model);
  Harness(const Harness&) = delete;
  Harness& operator=(const Harness&) = delete;

  puppet_status step(const puppet_user_frame& frame);
  puppet_instance* instance() { return instance_; }
  const puppet_model_info& info() const { return info_; }
  const puppet_character_pose& pose() const { return pose_; }
  const std::vector<std::int32_t>& rotations() const { return rotations_; }
  puppet_frame_trace trace() const;
  double max_step_rad() const;  // the model's blend limit
  std::int32_t max_step_mm() const;

 private:
  const ModelBytes& model_;
  ModelBytes workspace_;
  puppet_instance* instance_ = nullptr;
  puppet_model_info info_{};
  std::vector<std::int32_t> rotations_;
  puppet_character_pose pose_{};
};

// The angle (radians) of the turn between two q30 quaternions (absolute dot product).
double angle_between_q30(const std::int32_t* a, const std::int32_t* b);

// 64-bit FNV-1a over bytes, continuing from `hash`: the golden tests' fingerprint (defined
// byte by byte, so it is the same on every target).
std::uint64_t fnv1a(const void* bytes, std::size_t size,
                    std::uint64_t hash = 0xcbf29ce484222325ull);

// The fingerprint of the last step: the pose (rotations, root, class, user weight) and the
// trace's regression values and decision values, continuing from `hash`.
std::uint64_t hash_step(const Harness& harness, std::uint64_t hash);

}  // namespace puppet::test
