// The C API's contract around a frame: arguments checked, caller memory only, no global
// state (instances side by side give what each gives alone), reset is a fresh start.
#include <catch2/catch.hpp>

#include <cstring>
#include <vector>

#include "instance_harness.h"
#include "puppet/puppet.h"
#include "puppet/puppet.hpp"
#include "tiny_model.h"

using namespace puppet;

namespace {

puppet_user_frame frame_at(int f) {
  puppet_user_frame u = test::standing_user(0.2 * f);
  if (f % 7 == 3) u.tracking[5] = PUPPET_INFERRED;
  return u;
}

}  // namespace

TEST_CASE("init: workspace size, alignment, a bad model, NULLs") {
  const test::ModelBytes model = test::tiny_model();
  size_t bytes = 0;
  REQUIRE(puppet_workspace_size(model.data(), model.size(), &bytes) == PUPPET_OK);
  test::ModelBytes workspace(bytes + 8);
  puppet_instance* p = nullptr;
  CHECK(puppet_instance_init(workspace.data(), bytes - 8, model.data(), model.size(), &p) ==
        PUPPET_ERROR_WORKSPACE_TOO_SMALL);
  CHECK(p == nullptr);
  CHECK(puppet_instance_init(workspace.data() + 4, bytes, model.data(), model.size(), &p) ==
        PUPPET_ERROR_MISALIGNED);
  CHECK(puppet_instance_init(nullptr, bytes, model.data(), model.size(), &p) ==
        PUPPET_ERROR_NULL_ARGUMENT);
  test::ModelBytes damaged = model;
  damaged[100] ^= 1;
  CHECK(puppet_instance_init(workspace.data(), bytes, damaged.data(), damaged.size(), &p) ==
        PUPPET_ERROR_CHECKSUM);
  REQUIRE(puppet_instance_init(workspace.data(), bytes, model.data(), model.size(), &p) ==
          PUPPET_OK);

  // A pointer that is no instance is refused, as is a pose with too little room.
  std::vector<std::uint64_t> not_an_instance(64, 0);
  puppet_character_pose pose{};
  std::vector<std::int32_t> rotations(4 * 5);
  pose.rotations_q30 = rotations.data();
  pose.joint_capacity = 4;
  const puppet_user_frame u = frame_at(0);
  CHECK(puppet_step(reinterpret_cast<puppet_instance*>(not_an_instance.data()), &u, &pose) ==
        PUPPET_ERROR_NULL_ARGUMENT);
  CHECK(puppet_step(p, &u, &pose) == PUPPET_ERROR_BAD_ARGUMENT);
  pose.joint_capacity = 5;
  CHECK(puppet_step(p, &u, &pose) == PUPPET_OK);
  CHECK(puppet_step(p, nullptr, &pose) == PUPPET_ERROR_NULL_ARGUMENT);
  CHECK(std::string(puppet_status_message(PUPPET_ERROR_CHECKSUM)) ==
        "the model's checksum does not match (the file is damaged)");
}

TEST_CASE("instances side by side: no state is shared") {
  const test::ModelBytes model = test::tiny_model();
  // Alone, one stream each.
  std::vector<std::vector<std::int32_t>> alone_a, alone_b;
  {
    test::Harness a(model);
    for (int f = 0; f < 60; ++f) {
      REQUIRE(a.step(frame_at(f)) == PUPPET_OK);
      alone_a.push_back(a.rotations());
    }
  }
  {
    test::Harness b(model);
    for (int f = 0; f < 60; ++f) {
      REQUIRE(b.step(frame_at(f + 17)) == PUPPET_OK);
      alone_b.push_back(b.rotations());
    }
  }
  // Interleaved on the same model bytes.
  test::Harness a(model), b(model);
  for (int f = 0; f < 60; ++f) {
    REQUIRE(a.step(frame_at(f)) == PUPPET_OK);
    REQUIRE(b.step(frame_at(f + 17)) == PUPPET_OK);
    CHECK(a.rotations() == alone_a[static_cast<std::size_t>(f)]);
    CHECK(b.rotations() == alone_b[static_cast<std::size_t>(f)]);
  }
}

TEST_CASE("reset: the same outputs as a fresh instance") {
  const test::ModelBytes model = test::tiny_model();
  test::Harness fresh(model), reused(model);
  for (int f = 0; f < 40; ++f) REQUIRE(reused.step(frame_at(3 * f)) == PUPPET_OK);
  REQUIRE(puppet_reset(reused.instance()) == PUPPET_OK);
  for (int f = 0; f < 40; ++f) {
    REQUIRE(fresh.step(frame_at(f)) == PUPPET_OK);
    REQUIRE(reused.step(frame_at(f)) == PUPPET_OK);
    CHECK(fresh.rotations() == reused.rotations());
    CHECK(fresh.pose().class_index == reused.pose().class_index);
  }
}

TEST_CASE("the C++ face: the same calls") {
  const test::ModelBytes bytes = test::tiny_model();
  const puppet::Model model(bytes.data(), bytes.size());
  REQUIRE(model.ok());
  CHECK(model.info().character_joints == 5);
  test::ModelBytes workspace(model.workspace_bytes());
  puppet::Instance character;
  CHECK(!character);
  REQUIRE(character.init(workspace.data(), workspace.size(), model) == PUPPET_OK);
  CHECK(std::string(character.model_name()) == "tiny puppet");
  CHECK(std::string(character.class_name(1)) == "wave");
  std::vector<std::int32_t> rotations(4 * 5);
  puppet_character_pose pose{};
  pose.rotations_q30 = rotations.data();
  pose.joint_capacity = 5;
  CHECK(character.step(frame_at(0), &pose) == PUPPET_OK);
  const puppet::Model broken(bytes.data(), 40);
  CHECK(broken.status() == PUPPET_ERROR_TRUNCATED);
  CHECK(std::string(puppet::message(broken.status())) ==
        "the model is shorter than its header says (truncated)");
}
