// Broken files end in a FormatError that names the file and the place: a valid generated
// .gltf edited programmatically (JSON elements), fixtures with bad key data, and a .glb cut
// at several points (byte offsets).
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <limits>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/files.h"
#include "gltf/gltf.h"
#include "gltf_fixture.h"
#include "test_paths.h"

using namespace puppet::formats;
using nlohmann::json;
using puppet::test::GltfFixture;

namespace {

std::string dir() {
  return puppet::test::scratch_dir("gltf_malformed");
}

// The message of the FormatError reading `bytes` raises ("" when it reads fine).
std::string error_of(const std::string& bytes, const std::string& name, Location* where = nullptr) {
  std::string path = dir() + "/" + name;
  puppet::test::write_bytes(path, bytes);
  try {
    read_gltf(path);
  } catch (const FormatError& e) {
    if (where) *where = e.where();
    CHECK(e.where().file == path);
    return e.what();
  }
  return "";
}

// A valid written .gltf, parsed, for editing.
json valid_gltf() {
  puppet::formats::Skeleton s = puppet::test::small_skeleton();
  std::string path = dir() + "/valid.gltf";
  write_gltf(path, s, {puppet::test::small_clip(s, 4, 30)});
  return json::parse(read_file(path));
}

std::string edited(const std::function<void(json&)>& edit) {
  json j = valid_gltf();
  edit(j);
  return j.dump();
}

int first_rotation_sampler_input(const json& j) {
  return j["animations"][0]["samplers"][1]["input"];
}
int input_view(const json& j) {
  return j["accessors"][first_rotation_sampler_input(j)]["bufferView"];
}

GltfFixture one_channel(const std::vector<float>& times, const std::vector<float>& values,
                        const std::string& path, const std::string& interpolation = "LINEAR") {
  GltfFixture fx;
  fx.add_node("root", {}, {}, {1});
  fx.add_node("tip", {0, 1, 0});
  fx.add_skin({0, 1});
  int anim = fx.add_animation("a");
  fx.add_channel(anim, 1, path, fx.add_accessor(times, "SCALAR"),
                 fx.add_accessor(values, path == "rotation" ? "VEC4" : "VEC3"), interpolation);
  return fx;
}

}  // namespace

TEST_CASE("the unedited file reads") {
  CHECK(error_of(valid_gltf().dump(), "ok.gltf").empty());
}

TEST_CASE("structural damage names the JSON element") {
  struct Case {
    const char* name;
    std::function<void(json&)> edit;
    const char* expect;
  };
  const Case cases[] = {
      {"accessor count too large",
       [](json& j) { j["accessors"][first_rotation_sampler_input(j)]["count"] = 100000; },
       "accessors["},
      {"bufferView past the buffer", [](json& j) { j["bufferViews"][0]["byteOffset"] = 1 << 20; },
       "bufferViews[0]"},
      {"animation bufferView past the buffer",
       [](json& j) { j["bufferViews"][input_view(j)]["byteOffset"] = 1 << 20; }, "lie outside"},
      {"bufferView index out of range", [](json& j) { j["accessors"][0]["bufferView"] = 77; },
       "accessors[0]"},
      {"too few bind matrices", [](json& j) { j["accessors"][0]["count"] = 2; },
       "inverseBindMatrices"},
      {"input bufferView out of range",
       [](json& j) { j["accessors"][first_rotation_sampler_input(j)]["bufferView"] = 77; },
       "bufferView 77 out of range"},
      {"skin joint 999", [](json& j) { j["skins"][0]["joints"][1] = 999; }, "skins[0].joints[1]"},
      {"no skins", [](json& j) { j.erase("skins"); }, "skins"},
      {"node cycle", [](json& j) { j["nodes"][2]["children"] = {0}; }, "cycle"},
      {"two parents", [](json& j) { j["nodes"][3]["children"] = {2}; }, "more than one parent"},
      {"child out of range", [](json& j) { j["nodes"][0]["children"].push_back(500); },
       "nodes[0].children"},
      {"wrong component type",
       [](json& j) { j["accessors"][first_rotation_sampler_input(j)]["componentType"] = 5123; },
       "componentType"},
      {"wrong accessor type",
       [](json& j) {
         j["accessors"][j["animations"][0]["samplers"][1]["output"].get<int>()]["type"] = "VEC3";
       },
       "expected VEC4"},
      {"sampler index out of range",
       [](json& j) { j["animations"][0]["channels"][0]["sampler"] = 1000; },
       "animations[0].channels[0].sampler"},
      {"unknown interpolation",
       [](json& j) { j["animations"][0]["samplers"][0]["interpolation"] = "BOUNCY"; },
       "interpolation"},
      {"negative scale",
       [](json& j) {
         j["nodes"][1]["scale"] = {-1, 1, 1};
       },
       "nodes[1]"},
      {"huge translation",
       [](json& j) {
         j["nodes"][1]["translation"] = {1e300, 0, 0};
       },
       "nodes[1]"},
      {"negative count",
       [](json& j) { j["accessors"][first_rotation_sampler_input(j)]["count"] = -3; },
       "invalid glTF"},
      {"negative joint index", [](json& j) { j["skins"][0]["joints"][0] = -1; },
       "skins[0].joints[0]"},
      {"negative target node",
       [](json& j) { j["animations"][0]["channels"][0]["target"]["node"] = -5; }, "target.node"},
      {"zero rotation",
       [](json& j) {
         j["nodes"][1]["rotation"] = {0, 0, 0, 0};
       },
       "unit quaternion"},
      {"sparse accessor",
       [](json& j) {
         j["accessors"][0]["sparse"] = {{"count", 1},
                                        {"indices", {{"bufferView", 0}, {"componentType", 5125}}},
                                        {"values", {{"bufferView", 0}}}};
       },
       "sparse"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    std::string message = error_of(edited(c.edit), "edit.gltf");
    CHECK_THAT(message, Catch::Contains(c.expect));
  }
}

TEST_CASE("not JSON at all, or cut short") {
  std::string text = valid_gltf().dump();
  CHECK_THAT(error_of(text.substr(0, text.size() / 2), "half.gltf"),
             Catch::Contains("invalid glTF"));
  CHECK_THAT(error_of("", "empty.gltf"), Catch::Contains("empty"));
  CHECK_THAT(error_of("{\"asset\": {\"version\": \"2.0\"}}", "bare.gltf"),
             Catch::Contains("skins"));
  CHECK_THROWS_AS(read_gltf(dir() + "/does-not-exist.glb"), FormatError);
}

TEST_CASE("bad key data: times, counts, values") {
  struct Case {
    const char* name;
    GltfFixture fx;
    const char* expect;
  };
  const float nan = std::numeric_limits<float>::quiet_NaN();
  Case cases[] = {
      {"times not increasing", one_channel({0, 1, 1}, {0, 0, 0, 1, 1, 1, 2, 2, 2}, "translation"),
       "not after"},
      {"times decreasing", one_channel({0, 2, 1}, {0, 0, 0, 1, 1, 1, 2, 2, 2}, "translation"),
       "not after"},
      {"negative time", one_channel({-1, 1}, {0, 0, 0, 1, 1, 1}, "translation"), "negative"},
      {"too many outputs", one_channel({0, 1}, {0, 0, 0, 1, 1, 1, 2, 2, 2}, "translation"),
       "per key"},
      {"cubic needs three per key",
       one_channel({0, 1}, {0, 0, 0, 1, 1, 1}, "translation", "CUBICSPLINE"), "per key"},
      {"NaN value", one_channel({0, 1}, {0, nan, 0, 1, 1, 1}, "translation"), "non-finite"},
      {"NaN time", one_channel({0, nan}, {0, 0, 0, 1, 1, 1}, "translation"), "non-finite"},
      {"huge value", one_channel({0, 1}, {0, 3e30f, 0, 1, 1, 1}, "translation"), "out-of-range"},
      {"zero quaternion", one_channel({0, 1}, {0, 0, 0, 0, 0, 0, 0, 1}, "rotation"),
       "unit quaternion"},
      {"endless clip", one_channel({0, 1e6f}, {0, 0, 0, 1, 1, 1}, "translation"), "limit"},
  };
  for (const Case& c : cases) {
    INFO(c.name);
    CHECK_THAT(error_of(c.fx.gltf_text(), "keys.gltf"), Catch::Contains(c.expect));
    // In a GLB the same data errors point at a byte of the file.
    Location where;
    std::string message = error_of(c.fx.glb_bytes(), "keys.glb", &where);
    CHECK_THAT(message, Catch::Contains(c.expect));
    if (std::string(c.expect) == "non-finite") CHECK(where.has_byte);
  }
}

TEST_CASE("a .glb cut at any of several points is a FormatError with a byte offset") {
  puppet::formats::Skeleton s = puppet::test::small_skeleton();
  std::string path = dir() + "/whole.glb";
  write_gltf(path, s, {puppet::test::small_clip(s, 4, 30)});
  const std::string glb = read_file(path);
  REQUIRE(error_of(glb, "uncut.glb").empty());
  std::size_t json_length = static_cast<unsigned char>(glb[12]) |
                            static_cast<unsigned char>(glb[13]) << 8 |
                            static_cast<unsigned char>(glb[14]) << 16;
  const std::size_t cuts[] = {0,
                              3,
                              4,
                              11,
                              12,
                              16,
                              19,
                              20,
                              21,
                              20 + json_length / 2,
                              20 + json_length,
                              20 + json_length + 4,
                              20 + json_length + 8,
                              glb.size() / 2 + json_length / 2,
                              glb.size() - 4,
                              glb.size() - 1};
  for (std::size_t cut : cuts) {
    INFO("cut at " << cut);
    Location where;
    std::string message = error_of(glb.substr(0, cut), "cut.glb", &where);
    CHECK_FALSE(message.empty());
    if (cut >= 12) CHECK(where.has_byte);
  }
  // Declared length longer than the file, trailing garbage, a wrong version.
  std::string longer = glb + "xxxx";
  CHECK_THAT(error_of(longer, "long.glb"), Catch::Contains("trailing"));
  std::string v1 = glb;
  v1[4] = 1;
  CHECK_THAT(error_of(v1, "v1.glb"), Catch::Contains("version"));
  std::string big_chunk = glb;
  big_chunk[15] = 0x7f;
  CHECK_THAT(error_of(big_chunk, "chunk.glb"), Catch::Contains("past the end"));
}
