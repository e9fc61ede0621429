// write_gltf then read_gltf: the skeleton and every sampled frame come back within float32
// precision (positions 1e-3 mm, rotations 1e-5 rad), for .gltf and .glb alike; the written
// file carries the skin, inverse bind matrices and a skinned stick mesh; writing is atomic.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/files.h"
#include "gltf/gltf.h"
#include "gltf_fixture.h"
#include "test_paths.h"

using namespace puppet::formats;

namespace {

void check_same(const Skeleton& a, const Skeleton& b) {
  REQUIRE(a.size() == b.size());
  for (std::size_t j = 0; j < a.size(); ++j) {
    INFO("joint " << a.joints[j].name);
    CHECK(a.joints[j].name == b.joints[j].name);
    CHECK(a.joints[j].parent == b.joints[j].parent);
    CHECK(norm(a.joints[j].offset - b.joints[j].offset) < 1e-3);
    CHECK(angle_between(a.joints[j].rest_rotation, b.joints[j].rest_rotation) < 1e-5);
  }
}

void check_same(const Motion& a, const Motion& b) {
  CHECK(a.name == b.name);
  REQUIRE(a.frame_count() == b.frame_count());
  REQUIRE(a.joint_count == b.joint_count);
  for (std::size_t i = 0; i < a.rotations.size(); ++i) {
    CHECK(norm(a.translations[i] - b.translations[i]) < 1e-3);
    CHECK(angle_between(a.rotations[i], b.rotations[i]) < 1e-5);
  }
}

// The little-endian uint32 at `at`.
std::uint32_t u32(const std::string& bytes, std::size_t at) {
  std::uint32_t v = 0;
  for (int b = 3; b >= 0; --b) v = v << 8 | static_cast<unsigned char>(bytes[at + b]);
  return v;
}

}  // namespace

TEST_CASE("round trip through .gltf and .glb keeps skeleton and clips") {
  Skeleton skeleton = puppet::test::small_skeleton();
  Motion walk = puppet::test::small_clip(skeleton, 31, 30);
  Motion still = Motion::rest_pose(skeleton, 1, 30);
  still.name = "still";
  std::string dir = puppet::test::scratch_dir("gltf_roundtrip");
  for (const std::string ext : {"gltf", "glb"}) {
    INFO(ext);
    std::string path = dir + "/critter." + ext;
    write_gltf(path, skeleton, {walk, still});
    Character back = read_gltf(path);
    check_same(skeleton, back.skeleton);
    CHECK(back.skeleton.body.forward_known);
    REQUIRE(back.clips.size() == 2);
    check_same(walk, back.clips[0]);
    check_same(still, back.clips[1]);
  }
}

TEST_CASE("a write scale other than metres round trips with the matching read scale") {
  Skeleton skeleton = puppet::test::small_skeleton();
  Motion walk = puppet::test::small_clip(skeleton, 10, 24);
  std::string path = puppet::test::scratch_dir("gltf_roundtrip_scale") + "/cm.glb";
  write_gltf(path, skeleton, {walk}, 10.0);  // centimetres
  GltfOptions options;
  options.scale_to_mm = 10.0;
  options.sample_fps = 24;
  Character back = read_gltf(path, options);
  check_same(skeleton, back.skeleton);
  check_same(walk, back.clips[0]);
}

TEST_CASE("the written file has a skin, inverse bind matrices and a skinned stick mesh") {
  Skeleton skeleton = puppet::test::small_skeleton();
  std::string path = puppet::test::scratch_dir("gltf_structure") + "/critter.gltf";
  write_gltf(path, skeleton, {puppet::test::small_clip(skeleton, 5, 30)});
  auto json = nlohmann::json::parse(read_file(path));
  REQUIRE(json["buffers"].size() == 1);
  CHECK(json["buffers"][0]["uri"].get<std::string>().rfind("data:application/octet-stream;base64,",
                                                           0) == 0);
  const auto& skin = json["skins"][0];
  CHECK(skin["joints"].size() == skeleton.size());
  CHECK(json["accessors"][skin["inverseBindMatrices"].get<int>()]["count"] == skeleton.size());
  REQUIRE(json["meshes"].size() == 1);
  const auto& attributes = json["meshes"][0]["primitives"][0]["attributes"];
  CHECK(attributes.contains("POSITION"));
  CHECK(attributes.contains("JOINTS_0"));
  CHECK(attributes.contains("WEIGHTS_0"));
  // 3 bones, a box each: 8 vertices, 12 triangles.
  CHECK(json["accessors"][attributes["POSITION"].get<int>()]["count"] == 24);
  CHECK(json["accessors"][json["meshes"][0]["primitives"][0]["indices"].get<int>()]["count"] ==
        108);
  bool skinned_node = false;
  for (const auto& node : json["nodes"])
    skinned_node |= node.contains("skin") && node.contains("mesh");
  CHECK(skinned_node);
  const auto& anim = json["animations"][0];
  CHECK(anim["channels"].size() == 2 * skeleton.size());
  for (const auto& s : anim["samplers"]) CHECK(s.value("interpolation", "LINEAR") == "LINEAR");
}

// glTF requires min and max on POSITION and on animation inputs, and the Khronos validator
// refuses any that differs from the data (a viewer culls the mesh by them).
TEST_CASE("every accessor's min and max are the per-component extremes of its data") {
  Skeleton skeleton = puppet::test::small_skeleton();
  std::string path = puppet::test::scratch_dir("gltf_bounds") + "/critter.glb";
  write_gltf(path, skeleton, {puppet::test::small_clip(skeleton, 5, 30)});
  const std::string glb = read_file(path);
  // GLB: a 12-byte header, the JSON chunk (length, type, bytes), then the BIN chunk.
  const std::size_t json_length = u32(glb, 12);
  const auto json = nlohmann::json::parse(glb.substr(20, json_length));
  const std::size_t bin = 20 + json_length + 8;
  int bounded = 0;
  for (const auto& accessor : json["accessors"]) {
    if (!accessor.contains("min")) continue;
    REQUIRE(accessor["componentType"] == 5126);  // float
    const std::size_t n = accessor["min"].size();
    const auto& view = json["bufferViews"][accessor["bufferView"].get<int>()];
    const std::size_t start = bin + view.value("byteOffset", 0) + accessor.value("byteOffset", 0);
    std::vector<double> low(n, INFINITY), high(n, -INFINITY);
    for (std::size_t i = 0; i < accessor["count"].get<std::size_t>() * n; ++i) {
      const std::uint32_t bits = u32(glb, start + 4 * i);
      float v;
      std::memcpy(&v, &bits, sizeof v);
      low[i % n] = std::min<double>(low[i % n], v);
      high[i % n] = std::max<double>(high[i % n], v);
    }
    for (std::size_t c = 0; c < n; ++c) {
      CHECK(accessor["min"][c].get<double>() == low[c]);
      CHECK(accessor["max"][c].get<double>() == high[c]);
    }
    ++bounded;
  }
  CHECK(bounded >= 2);  // POSITION and at least one animation input
}

TEST_CASE("the writer refuses bad input and never leaves a partial file") {
  Skeleton skeleton = puppet::test::small_skeleton();
  std::string dir = puppet::test::scratch_dir("gltf_writer_refuses");
  CHECK_THROWS_AS(write_gltf(dir + "/x.fbx", skeleton, {}), FormatError);
  CHECK_THROWS_AS(write_gltf(dir + "/missing/dir/x.glb", skeleton, {}), FormatError);
  Motion wrong = Motion::rest_pose(skeleton, 3, 30);
  wrong.joint_count = 2;
  CHECK_THROWS_AS(write_gltf(dir + "/wrong.glb", skeleton, {wrong}), FormatError);
  Motion nan = Motion::rest_pose(skeleton, 3, 30);
  nan.translations[4].y = std::nan("");
  CHECK_THROWS_AS(write_gltf(dir + "/nan.glb", skeleton, {nan}), FormatError);
  Skeleton two_roots = skeleton;
  two_roots.joints[3].parent = -1;
  CHECK_THROWS_AS(write_gltf(dir + "/roots.glb", two_roots, {}), FormatError);
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    FAIL("left a file behind: " << entry.path());
  }
}

TEST_CASE("a single-joint skeleton still gets a visible mesh and round trips") {
  Skeleton one;
  one.joints = {{"only", -1, {0, 100, 0}, {}, false}};
  std::string path = puppet::test::scratch_dir("gltf_one_joint") + "/one.glb";
  write_gltf(path, one, {});
  Character back = read_gltf(path);
  check_same(one, back.skeleton);
  CHECK(back.clips.empty());
}
