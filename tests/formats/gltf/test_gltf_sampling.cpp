// Resampling against analytic values: generated files with LINEAR, STEP and CUBICSPLINE
// samplers on a two-joint rig, sampled at 4 fps so frames land on known times.
#include <catch2/catch.hpp>

#include <cmath>

#include "gltf/gltf.h"
#include "gltf_fixture.h"
#include "test_paths.h"

using namespace puppet::formats;
using puppet::test::GltfFixture;

namespace {

const double kS = std::sqrt(0.5);

// root (node 0) -> tip (node 1, 1 m up). Keys at t = 0 and t = 2 s.
GltfFixture two_keys(const std::string& interpolation) {
  GltfFixture fx;
  fx.add_node("root", {}, {}, {1});
  fx.add_node("tip", {0, 1, 0});
  fx.add_skin({0, 1});
  int anim = fx.add_animation(interpolation);
  int times = fx.add_accessor({0, 2}, "SCALAR");
  if (interpolation == "CUBICSPLINE") {
    // x: 0 -> 1 with zero tangents (smoothstep); y: 0 -> 0 with out-tangent 1 /s at key 0;
    // z: constant 2.
    int t = fx.add_accessor({0, 0, 0, /**/ 0, 0, 2, /**/ 0, 1, 0,   // key 0: in, value, out
                             0, 0, 0, /**/ 1, 0, 2, /**/ 0, 0, 0},  // key 1
                            "VEC3");
    int r =
        fx.add_accessor({0, 0, 0, 0, /**/ 0, 0, 0,         1,         /**/ 0, 0, 0, 0,  // identity
                         0, 0, 0, 0, /**/ 0, 0, float(kS), float(kS), /**/ 0, 0, 0, 0},
                        "VEC4");
    fx.add_channel(anim, 0, "translation", times, t, interpolation);
    fx.add_channel(anim, 1, "rotation", times, r, interpolation);
  } else {
    int t = fx.add_accessor({0, 0, 0, 2, 4, 6}, "VEC3");
    int r =
        fx.add_accessor({0, 0, 0, 1, 0, 0, float(kS), float(kS)}, "VEC4");  // 0 -> 90 deg about z
    fx.add_channel(anim, 0, "translation", times, t, interpolation);
    fx.add_channel(anim, 1, "rotation", times, r, interpolation);
  }
  return fx;
}

Character read_fixture(const GltfFixture& fx, const std::string& name, bool binary = false) {
  std::string path =
      puppet::test::scratch_dir("gltf_sampling_" + name) + "/f." + (binary ? "glb" : "gltf");
  puppet::test::write_bytes(path, binary ? fx.glb_bytes() : fx.gltf_text());
  GltfOptions options;
  options.sample_fps = 4;
  return read_gltf(path, options);
}

double z_angle(const Quat& q) {
  return 2 * std::atan2(q.z, q.w);
}

}  // namespace

TEST_CASE("LINEAR: lerp for translations, slerp for rotations") {
  for (bool binary : {false, true}) {
    Character c = read_fixture(two_keys("LINEAR"), "linear", binary);
    const Motion& m = c.clips.at(0);
    CHECK(m.name == "LINEAR");
    REQUIRE(m.frame_count() == 9);  // 0 .. 2 s at 4 fps
    for (std::size_t f = 0; f < 9; ++f) {
      double u = static_cast<double>(f) / 8;
      CHECK(norm(m.translation(f, 0) - Vec3{2000 * u, 4000 * u, 6000 * u}) < 1e-3);
      CHECK(z_angle(m.rotation(f, 1)) == Approx(kPi / 2 * u).margin(1e-6));
      CHECK(norm(m.translation(f, 1) - Vec3{0, 1000, 0}) < 1e-9);  // not animated: rest
    }
  }
}

TEST_CASE("STEP: holds each key until the next") {
  const Motion m = read_fixture(two_keys("STEP"), "step").clips.at(0);
  for (std::size_t f = 0; f < 8; ++f) {
    CHECK(norm(m.translation(f, 0)) < 1e-9);
    CHECK(std::fabs(z_angle(m.rotation(f, 1))) < 1e-9);
  }
  CHECK(norm(m.translation(8, 0) - Vec3{2000, 4000, 6000}) < 1e-3);
  CHECK(z_angle(m.rotation(8, 1)) == Approx(kPi / 2).margin(1e-6));
}

TEST_CASE("CUBICSPLINE: Hermite with the stored tangents scaled by the key interval") {
  const Motion m = read_fixture(two_keys("CUBICSPLINE"), "cubic").clips.at(0);
  REQUIRE(m.frame_count() == 9);
  for (std::size_t f = 0; f < 9; ++f) {
    double u = static_cast<double>(f) / 8, dt = 2;
    double smooth = 3 * u * u - 2 * u * u * u;
    Vec3 expected{1000 * smooth, 1000 * dt * (u * u * u - 2 * u * u + u), 2000};
    INFO("frame " << f);
    CHECK(norm(m.translation(f, 0) - expected) < 1e-3);
    // Rotation: normalize((1 - s) * identity + s * q90) with zero tangents.
    double angle = 2 * std::atan2(smooth * kS, (1 - smooth) + smooth * kS);
    CHECK(z_angle(m.rotation(f, 1)) == Approx(angle).margin(1e-6));
    CHECK(std::fabs(std::sqrt(dot(m.rotation(f, 1), m.rotation(f, 1))) - 1) < 1e-12);
  }
}

TEST_CASE("clips span [0, last key]; before the first key the first value holds") {
  GltfFixture fx;
  fx.add_node("root", {}, {}, {1});
  fx.add_node("tip", {0, 1, 0});
  fx.add_skin({0, 1});
  int anim = fx.add_animation("");
  int times = fx.add_accessor({0.5f, 1.0f}, "SCALAR");
  fx.add_channel(anim, 1, "translation", times, fx.add_accessor({0, 1, 0, 0, 3, 0}, "VEC3"));
  anim = fx.add_animation("second");
  Character c = read_fixture(fx, "span");
  REQUIRE(c.clips.size() == 2);
  CHECK(c.clips[0].name == "animation0");
  REQUIRE(c.clips[0].frame_count() == 5);
  CHECK(c.clips[0].translation(0, 1).y == Approx(1000));
  CHECK(c.clips[0].translation(1, 1).y == Approx(1000));
  CHECK(c.clips[0].translation(3, 1).y == Approx(2000));
  CHECK(c.clips[0].translation(4, 1).y == Approx(3000));
  CHECK(c.clips[1].frame_count() == 1);  // no channels: one rest frame
}

TEST_CASE("channels on nodes outside the skeleton are ignored") {
  GltfFixture fx = two_keys("LINEAR");
  int mesh = fx.add_node("mesh_node", {5, 5, 5});
  fx.doc["scenes"][0]["nodes"].push_back(mesh);
  int times = fx.add_accessor({0, 10}, "SCALAR");
  fx.add_channel(0, mesh, "translation", times, fx.add_accessor({0, 0, 0, 1, 1, 1}, "VEC3"));
  const Motion m = read_fixture(fx, "ignored").clips.at(0);
  CHECK(m.frame_count() == 9);  // the 10 s channel does not lengthen the clip
}
