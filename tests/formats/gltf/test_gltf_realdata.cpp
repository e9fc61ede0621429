// The real characters in ../shared/data/characters/glb (see SOURCES.md there): every file
// reads, skeletons and clips match what the sources say, helper bones can be excluded
// without moving the kept joints, and a write/read round trip keeps Fox intact.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <regex>

#include "gltf/gltf.h"
#include "gltf_fixture.h"
#include "test_paths.h"

using namespace puppet::formats;
using puppet::test::shared_data;

namespace {

std::string data(const std::string& name) {
  return shared_data("characters/glb/" + name);
}

struct ClipFact {
  const char* name;
  double seconds;  // as SOURCES.md gives it, to 0.01 s
};

// Resampled at 30 fps, a clip lasts its last key time to within half a frame.
void check_clips(const Character& c, std::initializer_list<ClipFact> facts) {
  for (const ClipFact& fact : facts) {
    INFO("clip " << fact.name);
    const Motion* m = c.find_clip(fact.name);
    REQUIRE(m != nullptr);
    CHECK(m->joint_count == c.skeleton.size());
    CHECK(std::fabs(m->duration_s() - fact.seconds) <= 0.5 / 30 + 0.01);
  }
}

std::string parent_of(const Skeleton& s, const std::string& joint) {
  int j = s.find(joint);
  if (j < 0) return "<no joint " + joint + ">";
  int p = s.joints[static_cast<std::size_t>(j)].parent;
  return p < 0 ? "" : s.joints[static_cast<std::size_t>(p)].name;
}

}  // namespace

TEST_CASE("every file in characters/glb reads into a valid character") {
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(shared_data("characters/glb"))) {
    INFO(entry.path().string());
    Character c = read_gltf(entry.path().string());
    REQUIRE_NOTHROW(c.skeleton.validate());
    CHECK(c.skeleton.body.forward_known);
    CHECK(!c.clips.empty());
    for (const Motion& m : c.clips) {
      CHECK(m.frame_count() >= 1);
      CHECK(m.rotations.size() == m.frame_count() * c.skeleton.size());
    }
    ++files;
  }
  CHECK(files >= 3);
}

TEST_CASE("Fox: 24 skin joints, clips Survey, Walk and Run") {
  Character fox = read_gltf(data("Fox.glb"));
  // The 24 skin joints have one top joint (_rootJoint), so no ancestor is added.
  CHECK(fox.skeleton.size() == 24);
  CHECK(fox.skeleton.joints[0].name == "_rootJoint");
  CHECK(fox.skeleton.find("b_Tail03_014") >= 0);
  CHECK(parent_of(fox.skeleton, "b_Tail01_012") == "b_Hip_01");
  CHECK(parent_of(fox.skeleton, "b_LeftUpperArm_09") == "b_Spine02_03");
  REQUIRE(fox.clips.size() == 3);
  check_clips(fox, {{"Survey", 3.42}, {"Walk", 0.71}, {"Run", 1.16}});
  // Frames: round(last key time * 30) + 1; Survey ends at 3.4167 s.
  CHECK(fox.find_clip("Survey")->frame_count() == 104);
  CHECK(fox.find_clip("Walk")->frame_count() == 22);
  CHECK(fox.find_clip("Run")->frame_count() == 36);
}

TEST_CASE("Husky: 49 skin joints plus the armature, helper bones can be excluded") {
  Character husky = read_gltf(data("Husky.glb"));
  // The skin's top joints (Body and the four IK bones) hang under AnimalArmature, which the
  // reader adds to join them into one tree.
  CHECK(husky.skeleton.size() == 50);
  CHECK(husky.skeleton.joints[0].name == "AnimalArmature");
  CHECK(parent_of(husky.skeleton, "Ear1.L") == "Neck3");  // not Head, as SOURCES.md warns
  CHECK(husky.clips.size() == 12);
  check_clips(husky, {{"Walk", 1.04}, {"Idle", 3.33}, {"Gallop", 0.54}, {"Idle_2_HeadLow", 4.0}});

  GltfOptions options;
  options.exclude_patterns = {"^(IK|Pole|FF)"};
  Character clean = read_gltf(data("Husky.glb"), options);
  const std::regex helper("^(IK|Pole|FF)");
  std::size_t helpers = 0;
  for (const Joint& j : husky.skeleton.joints) helpers += std::regex_search(j.name, helper);
  CHECK(helpers == 12);
  CHECK(clean.skeleton.size() == husky.skeleton.size() - helpers);
  for (const Joint& j : clean.skeleton.joints) CHECK_FALSE(std::regex_search(j.name, helper));
  REQUIRE_NOTHROW(clean.skeleton.validate());

  // Dropping helpers moves no kept joint: world positions agree at every frame.
  for (const std::string clip : {"Walk", "Gallop"}) {
    const Motion& a = *husky.find_clip(clip);
    const Motion& b = *clean.find_clip(clip);
    REQUIRE(a.frame_count() == b.frame_count());
    double worst = 0;
    for (std::size_t f = 0; f < a.frame_count(); ++f) {
      auto pa = puppet::test::world_positions(husky.skeleton, a, f);
      auto pb = puppet::test::world_positions(clean.skeleton, b, f);
      for (std::size_t j = 0; j < clean.skeleton.size(); ++j) {
        std::size_t k =
            static_cast<std::size_t>(husky.skeleton.find(clean.skeleton.joints[j].name));
        worst = std::max(worst, norm(pa[k] - pb[j]));
      }
    }
    CHECK(worst < 1e-6);
  }
}

TEST_CASE("SimpleSkin: 2-joint skin, one unnamed animation") {
  GltfOptions options;
  options.sample_fps = 2;
  Character c = read_gltf(data("SimpleSkin.gltf"), options);
  CHECK(c.skeleton.size() == 2);
  CHECK(c.skeleton.joints[1].parent == 0);
  CHECK(c.skeleton.joints[0].name == "node1");  // the nodes have no names
  REQUIRE(c.clips.size() == 1);
  CHECK(c.clips[0].name == "animation0");
  CHECK(c.clips[0].frame_count() == 12);  // keys every 0.5 s up to 5.5 s
  // The second joint bends while the first stays at rest.
  double bend = 0;
  for (std::size_t f = 0; f < c.clips[0].frame_count(); ++f) {
    bend = std::max(bend,
                    angle_between(c.clips[0].rotation(f, 1), c.skeleton.joints[1].rest_rotation));
    CHECK(angle_between(c.clips[0].rotation(f, 0), c.skeleton.joints[0].rest_rotation) < 1e-9);
  }
  CHECK(bend > 0.5);
}

TEST_CASE("Fox and Husky survive write_gltf then read_gltf") {
  for (const std::string name : {"Fox.glb", "Husky.glb"}) {
    INFO(name);
    // Fox is centimetre-like: at 10 mm per unit its values stay where float32 keeps 1e-4 mm.
    GltfOptions options;
    options.scale_to_mm = name == "Fox.glb" ? 10 : 1000;
    Character original = read_gltf(data(name), options);
    std::string out = puppet::test::scratch_dir("gltf_realdata_roundtrip") + "/" + name;
    write_gltf(out, original.skeleton, original.clips);
    Character back = read_gltf(out);  // written at the default 1000 mm per unit
    REQUIRE(back.skeleton.size() == original.skeleton.size());
    for (std::size_t j = 0; j < back.skeleton.size(); ++j) {
      CHECK(back.skeleton.joints[j].name == original.skeleton.joints[j].name);
      CHECK(back.skeleton.joints[j].parent == original.skeleton.joints[j].parent);
      CHECK(norm(back.skeleton.joints[j].offset - original.skeleton.joints[j].offset) < 1e-3);
    }
    REQUIRE(back.clips.size() == original.clips.size());
    double worst_mm = 0, worst_rad = 0;
    for (std::size_t c = 0; c < back.clips.size(); ++c) {
      CHECK(back.clips[c].name == original.clips[c].name);
      REQUIRE(back.clips[c].frame_count() == original.clips[c].frame_count());
      for (std::size_t i = 0; i < back.clips[c].rotations.size(); ++i) {
        worst_mm = std::max(
            worst_mm, norm(back.clips[c].translations[i] - original.clips[c].translations[i]));
        worst_rad = std::max(
            worst_rad, angle_between(back.clips[c].rotations[i], original.clips[c].rotations[i]));
      }
    }
    CHECK(worst_mm < 1e-3);
    CHECK(worst_rad < 1e-5);
  }
}
