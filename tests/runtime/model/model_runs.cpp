#include "model_runs.h"

#include <catch2/catch.hpp>

#include <cstdlib>
#include <cstring>
#include <random>
#include <vector>

#include "puppet/puppet.h"

namespace puppet::test {
void run_frames(const ModelBytes& model, int frames) {
  size_t bytes = 0;
  REQUIRE(puppet_workspace_size(model.data(), model.size(), &bytes) == PUPPET_OK);
  ModelBytes workspace(bytes);  // exactly the size asked: ASan sees a write past it
  puppet_instance* instance = nullptr;
  REQUIRE(puppet_instance_init(workspace.data(), workspace.size(), model.data(), model.size(),
                               &instance) == PUPPET_OK);
  puppet_model_info info;
  REQUIRE(puppet_instance_info(instance, &info) == PUPPET_OK);
  for (uint32_t j = 0; j < info.character_joints; ++j) {
    puppet_joint_info joint;
    REQUIRE(puppet_joint(instance, j, &joint) == PUPPET_OK);
    CHECK(std::strlen(joint.name) < info.model_bytes);
    CHECK(joint.parent < static_cast<int32_t>(j));
  }
  for (uint32_t k = 0; k < info.classes; ++k) CHECK(puppet_class_name(instance, k) != nullptr);
  CHECK(puppet_class_name(instance, info.classes) == nullptr);
  CHECK(puppet_model_name(instance) != nullptr);

  // Room for exactly the joints: ASan sees a write past the pose too.
  std::vector<int32_t> rotations(4 * std::size_t{info.character_joints});
  puppet_character_pose pose{};
  pose.rotations_q30 = rotations.data();
  pose.joint_capacity = info.character_joints;
  std::mt19937 random(3);
  for (int f = 0; f < frames; ++f) {
    puppet_user_frame frame = standing_user(0.3 * f);
    switch (f % 4) {
      case 1:  // joints lost and inferred, one impossible value
        frame.tracking[5] = PUPPET_NOT_TRACKED;
        frame.tracking[9] = PUPPET_INFERRED;
        frame.position_mm[7][0] = INT32_MIN;
        break;
      case 2:  // garbage everywhere, states out of range
        for (auto& p : frame.position_mm) {
          for (int32_t& c : p) c = static_cast<int32_t>(random());
        }
        for (uint8_t& s : frame.tracking) s = static_cast<uint8_t>(random());
        break;
      case 3:  // the user leaves
        frame.user_present = 0;
        break;
    }
    REQUIRE(puppet_step(instance, &frame, &pose) == PUPPET_OK);
    for (uint32_t j = 0; j < info.character_joints; ++j) {
      // Unit quaternions in q30: every component within [-1, 1].
      for (int c = 0; c < 4; ++c) CHECK(std::abs(int64_t{rotations[4 * j + c]}) <= (1 << 30));
    }
  }
  CHECK(puppet_reset(instance) == PUPPET_OK);
}

}  // namespace puppet::test
