// The solids synthetic bodies are made of, cast into the depth camera: a sphere, a capsule,
// a tapered cone and an ellipsoid at known places render where and as deep as geometry says,
// and every hit lies on the solid's surface.
#include <catch2/catch.hpp>

#include <cmath>

#include "tracker/random_stream.h"
#include "tracker/synthetic/ray_cast.h"
#include "tracker/synthetic/volume.h"

using namespace puppet;
using namespace puppet::trainer::tracker;
using namespace puppet::trainer::tracker::synthetic;
using formats::Vec3;

namespace {

DepthHits cast(const std::vector<Volume>& solids, const DepthCamera& camera = {}) {
  DepthHits hits = empty_hits(camera, whole_image(camera), {});
  cast_solids(solids, camera, hits);
  return hits;
}

double depth_at(const DepthHits& h, int col, int row) {
  return h.depth_mm[static_cast<std::size_t>(row) * static_cast<std::size_t>(h.width) +
                    static_cast<std::size_t>(col)];
}

// The nearer root of |t * ray - c|^2 = r^2.
double sphere_depth(const Vec3& ray, const Vec3& c, double r) {
  const double a = formats::dot(ray, ray), b = formats::dot(ray, c);
  const double disc = b * b - a * (formats::dot(c, c) - r * r);
  return disc < 0 ? kNoHit : (b - std::sqrt(disc)) / a;
}

}  // namespace

TEST_CASE("a sphere renders where and as deep as geometry says") {
  const DepthCamera camera;
  const Vec3 centre{120, -80, 2000};
  const double r = 100;
  const DepthHits hits = cast({round_cone(centre, centre, r, r)});
  const double col = camera.column_of(centre), row = camera.row_of(centre);
  // The silhouette is the cone of rays tangent to the sphere.
  std::size_t checked = 0;
  for (int y = 0; y < camera.height; ++y) {
    for (int x = 0; x < camera.width; ++x) {
      const Vec3 ray = camera.point_at(x, y, 1);
      const double expected = sphere_depth(ray, centre, r);
      const double got = depth_at(hits, x, y);
      if (expected == kNoHit) {
        CHECK(got == kNoHit);
      } else {
        CHECK(got == Approx(expected).epsilon(1e-9));
        ++checked;
      }
    }
  }
  const double angular = std::asin(r / formats::norm(centre));
  const double pixels_expected = formats::kPi * std::pow(camera.focal_px * std::tan(angular), 2);
  CHECK(static_cast<double>(checked) == Approx(pixels_expected).epsilon(0.08));
  // Its centre's pixel sees the point nearest the sensor, r before the centre along the
  // line of sight.
  CHECK(depth_at(hits, static_cast<int>(std::lround(col)), static_cast<int>(std::lround(row))) ==
        Approx(centre.z * (1 - r / formats::norm(centre))).margin(1.0));
}

TEST_CASE("a capsule across the view is a cylinder's depth along its middle row") {
  const DepthCamera camera;
  // Along x at depth 2500: a ray in the plane y = 0 meets the cylinder at z = 2500 - 60.
  const DepthHits hits = cast({round_cone({-200, 0, 2500}, {200, 0, 2500}, 60, 60)});
  const int row = 120;
  const double first = camera.column_of({-200, 0, 2440}), last = camera.column_of({200, 0, 2440});
  for (int col = static_cast<int>(std::ceil(first)); col <= static_cast<int>(last); ++col) {
    CHECK(depth_at(hits, col, row) == Approx(2440).epsilon(1e-12));
  }
  // The end caps are spheres: past the segment's ends the depth rises.
  const int beyond = static_cast<int>(std::floor(first)) - 2;
  CHECK(depth_at(hits, beyond, row) > 2440);
  // Across it, the cylinder's silhouette is 2 * f * tan(asin(60 / 2500)) pixels tall.
  int tall = 0;
  for (int y = 0; y < camera.height; ++y) tall += depth_at(hits, 160, y) != kNoHit;
  CHECK(tall == Approx(2 * camera.focal_px * std::tan(std::asin(60.0 / 2500))).margin(1.01));
}

TEST_CASE("an ellipsoid's nearest point lies its depth semi-axis before its centre") {
  const DepthCamera camera;
  const DepthHits hits =
      cast({ellipsoid({0, 0, 3000}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {150, 220, 90})});
  CHECK(depth_at(hits, 160, 120) == Approx(2910).epsilon(1e-12));
  // Wider than tall in pixels as in millimetres (at the centre's depth).
  int wide = 0, tall = 0;
  for (int x = 0; x < camera.width; ++x) wide += depth_at(hits, x, 120) != kNoHit;
  for (int y = 0; y < camera.height; ++y) tall += depth_at(hits, 160, y) != kNoHit;
  CHECK(wide == Approx(2 * 150 * camera.focal_px / 3000).margin(2));
  CHECK(tall == Approx(2 * 220 * camera.focal_px / 3000).margin(2));
}

TEST_CASE("every hit on a tapered, stretched round cone lies on its surface") {
  RandomStream random(5);
  const DepthCamera camera;
  int hits_seen = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Vec3 a{random.uniform(-400, 400), random.uniform(-300, 300), random.uniform(1500, 3500)};
    const Vec3 b =
        a + Vec3{random.uniform(-400, 400), random.uniform(-400, 400), random.uniform(-400, 400)};
    const double ra = random.uniform(20, 120), rb = random.uniform(20, 120);
    const Volume v = elliptic_round_cone(a, b, ra, rb, {random.uniform(-1, 1), 1, 0.3},
                                         random.uniform(0.4, 1.0), random.uniform(0.3, 1.0));
    for (int k = 0; k < 50; ++k) {
      // Rays toward points of its bounding box: most hit, some graze past.
      const Vec3 aim{random.uniform(v.low.x, v.high.x), random.uniform(v.low.y, v.high.y),
                     random.uniform(v.low.z, v.high.z)};
      const Vec3 ray = aim * (1.0 / aim.z);
      const double t = first_hit(v, ray);
      if (t == kNoHit) {
        // A miss: no point along the ray is inside.
        for (double z = 500; z < 5000; z += 25) CHECK_FALSE(contains(v, ray * z, -1e-6));
        continue;
      }
      ++hits_seen;
      CHECK(contains(v, ray * t, 1e-6));
      CHECK_FALSE(contains(v, ray * (t - 0.01), -1e-6));
      for (int axis = 0; axis < 3; ++axis) {
        CHECK(ray[axis] * t >= v.low[axis] - 1e-6);
        CHECK(ray[axis] * t <= v.high[axis] + 1e-6);
      }
    }
  }
  CHECK(hits_seen > 2000);
}

TEST_CASE("the caster keeps the nearer of two solids and says which") {
  const DepthHits hits = cast({round_cone({0, 0, 3000}, {0, 0, 3000}, 200, 200),
                               round_cone({0, 0, 2000}, {0, 0, 2000}, 50, 50)});
  CHECK(depth_at(hits, 160, 120) == Approx(1950).margin(0.5));
  CHECK(hits.solid[120 * 320 + 160] == 1);
  CHECK(hits.solid[120 * 320 + 160 + 15] == 0);  // beside the small sphere: the large one
}
