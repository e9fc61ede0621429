// Which nodes become joints and with what rest transforms: connecting ancestors, excluded
// joints composed into their children (at rest and while animated), folded uniform scale,
// matrices, refused non-uniform scale, names made unique.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/error.h"
#include "gltf/gltf.h"
#include "gltf_fixture.h"
#include "test_paths.h"

using namespace puppet::formats;
using puppet::test::GltfFixture;

namespace {

const float kS = static_cast<float>(std::sqrt(0.5));

Character read_fixture(const GltfFixture& fx, const std::string& name,
                       const GltfOptions& options = {}) {
  std::string path = puppet::test::scratch_dir("gltf_skeleton_" + name) + "/f.gltf";
  puppet::test::write_bytes(path, fx.gltf_text());
  return read_gltf(path, options);
}

// scene root (node 0, not a joint, moved 1 m in x) -> root -> helper (90 deg about z) -> leaf
GltfFixture helper_chain() {
  GltfFixture fx;
  fx.add_node("scene_root", {1, 0, 0}, {}, {1});
  fx.add_node("root", {0, 0.5, 0}, {}, {2});
  fx.add_node("helper", {0, 1, 0}, {0, 0, kS, kS}, {3});
  fx.add_node("leaf", {1, 0, 0});
  fx.add_skin({1, 2, 3});
  int anim = fx.add_animation("bend");
  int times = fx.add_accessor({0, 1}, "SCALAR");
  fx.add_channel(anim, 2, "rotation", times, fx.add_accessor({0, 0, 0, 1, 0, 0, kS, kS}, "VEC4"));
  return fx;
}

}  // namespace

TEST_CASE(
    "skeleton: skin joints in parent-before-child order, nodes above composed into the root") {
  Character c = read_fixture(helper_chain(), "plain");
  REQUIRE(c.skeleton.size() == 3);
  CHECK(c.skeleton.joints[0].name == "root");
  CHECK(norm(c.skeleton.joints[0].offset - Vec3{1000, 500, 0}) <
        1e-9);  // scene_root's 1 m folded in
  CHECK(norm(c.skeleton.joints[2].offset - Vec3{1000, 0, 0}) < 1e-9);
  CHECK(c.skeleton.body.up == Vec3{0, 1, 0});
  CHECK(c.skeleton.body.forward == Vec3{0, 0, 1});
}

TEST_CASE("excluded joints: children re-parented with composed transforms, in every frame") {
  GltfOptions options;
  options.exclude_patterns = {"^help"};
  Character all = read_fixture(helper_chain(), "all");
  Character kept = read_fixture(helper_chain(), "kept", options);
  REQUIRE(kept.skeleton.size() == 2);
  CHECK(kept.skeleton.joints[1].name == "leaf");
  CHECK(kept.skeleton.joints[1].parent == 0);
  // helper at (0, 1, 0) rotated 90 deg about z: leaf's (1, 0, 0) becomes (0, 1, 0).
  CHECK(norm(kept.skeleton.joints[1].offset - Vec3{0, 2000, 0}) < 1e-9);
  CHECK(angle_between(kept.skeleton.joints[1].rest_rotation, axis_angle({0, 0, 1}, kPi / 2)) <
        1e-9);
  const Motion& a = all.clips.at(0);
  const Motion& b = kept.clips.at(0);
  REQUIRE(a.frame_count() == b.frame_count());
  for (std::size_t f = 0; f < a.frame_count(); ++f) {
    auto pa = puppet::test::world_positions(all.skeleton, a, f);
    auto pb = puppet::test::world_positions(kept.skeleton, b, f);
    CHECK(norm(pa[2] - pb[1]) < 1e-9);
  }
  // The animation's first key puts the helper at identity: the leaf sits at (1000, 1000, 0).
  CHECK(norm(b.translation(0, 1) - Vec3{1000, 1000, 0}) < 1e-6);
}

TEST_CASE("exclusion can't remove the root; a bad regex is a FormatError") {
  GltfOptions options;
  options.exclude_patterns = {"^root$"};
  CHECK_THROWS_AS(read_fixture(helper_chain(), "noroot", options), FormatError);
  options.exclude_patterns = {"(unclosed"};
  CHECK_THROWS_AS(read_fixture(helper_chain(), "badregex", options), FormatError);
}

TEST_CASE("skin joints in sibling branches get their common ancestor added") {
  GltfFixture fx;
  fx.add_node("armature", {}, {}, {1, 2});
  fx.add_node("body", {0, 1, 0});
  fx.add_node("ik", {1, 0, 0});
  fx.add_skin({1, 2});
  Character c = read_fixture(fx, "lca");
  REQUIRE(c.skeleton.size() == 3);
  CHECK(c.skeleton.joints[0].name == "armature");
  CHECK(c.skeleton.joints[1].name == "body");
  CHECK(c.skeleton.joints[2].name == "ik");
  CHECK(c.skeleton.joints[2].parent == 0);
}

TEST_CASE("uniform node scale folds into the offsets below; non-uniform scale is refused") {
  GltfFixture fx;
  fx.add_node("root", {}, {}, {1});
  fx.add_node("tip", {0, 1, 0});
  fx.add_skin({0, 1});
  fx.doc["nodes"][0]["scale"] = {2, 2, 2};
  Character c = read_fixture(fx, "scale");
  CHECK(norm(c.skeleton.joints[1].offset - Vec3{0, 2000, 0}) < 1e-9);
  fx.doc["nodes"][0]["scale"] = {2, 1, 1};
  CHECK_THROWS_AS(read_fixture(fx, "nonuniform"), FormatError);
  fx.doc["nodes"][0]["scale"] = {-1, -1, -1};
  CHECK_THROWS_AS(read_fixture(fx, "mirror"), FormatError);
}

TEST_CASE("a node matrix is decomposed into rotation and translation") {
  GltfFixture fx;
  fx.add_node("root", {}, {}, {1});
  fx.add_node("tip");
  fx.add_skin({0, 1});
  // 90 deg about z, then 3 m along x; column-major.
  fx.doc["nodes"][1]["matrix"] = {0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 3, 0, 0, 1};
  Character c = read_fixture(fx, "matrix");
  CHECK(norm(c.skeleton.joints[1].offset - Vec3{3000, 0, 0}) < 1e-9);
  CHECK(angle_between(c.skeleton.joints[1].rest_rotation, axis_angle({0, 0, 1}, kPi / 2)) < 1e-9);
}

TEST_CASE("empty and duplicate node names become unique joint names") {
  GltfFixture fx;
  fx.add_node("", {}, {}, {1, 2});
  fx.add_node("leg");
  fx.add_node("leg");
  fx.add_skin({0, 1, 2});
  Character c = read_fixture(fx, "names");
  REQUIRE_NOTHROW(c.skeleton.validate());
  CHECK(c.skeleton.joints[0].name == "node0");
  CHECK(c.skeleton.joints[1].name == "leg");
  CHECK(c.skeleton.joints[2].name == "leg_node2");
}
