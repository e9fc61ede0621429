// The Kinect v1 sensor model: the nominal raw-to-mm curve and its inverse, the disparity
// steps, the noise models' statistics against their formulas, the projector's shadows and
// the edge bleed at the widths geometry gives, and the generator's distributions.
#include <catch2/catch.hpp>

#include <cmath>

#include "tracker/synthetic/calibration.h"
#include "tracker/synthetic/kinect_depth.h"
#include "tracker/synthetic/volume.h"

using namespace puppet;
using namespace puppet::trainer::tracker;
using namespace puppet::trainer::tracker::synthetic;

namespace {

// A flat wall at `z_mm` filling the view.
DepthHits wall(const DepthCamera& camera, double z_mm) {
  DepthHits h = empty_hits(camera, whole_image(camera), {});
  std::fill(h.depth_mm.begin(), h.depth_mm.end(), z_mm);
  std::fill(h.solid.begin(), h.solid.end(), 0);
  return h;
}

// The sensor doing nothing to the true depth but read it.
SensorSettings bare() {
  SensorSettings s = msr_like_sensor();
  s.quantise = false;
  s.bleed_px = 0;
  return s;
}

struct Stats {
  double mean = 0, sd = 0;
};
Stats stats_of(const std::vector<std::uint16_t>& v) {
  double sum = 0, sum2 = 0, n = 0;
  for (std::uint16_t x : v) {
    if (!x) continue;
    sum += x, sum2 += static_cast<double>(x) * x, ++n;
  }
  const double mean = sum / n;
  return {mean, std::sqrt(sum2 / n - mean * mean)};
}

}  // namespace

TEST_CASE("raw disparity and millimetres are each other's inverse on the nominal curve") {
  for (double mm = 450; mm < 8000; mm += 37) {
    CHECK(millimetres_from_raw(raw_from_millimetres(mm)) == Approx(mm).epsilon(1e-12));
  }
  // The curve's figures in tracker-notes.md: z = 1 / (raw * -0.0030711016 + 3.3309495161) m.
  CHECK(millimetres_from_raw(0) == Approx(1000 / 3.3309495161));
  CHECK(millimetres_from_raw(800) == Approx(1000 / (800 * -0.0030711016 + 3.3309495161)));
  CHECK(millimetres_from_raw(1085) == 0);  // past the curve's pole (raw 1084.6): no depth
  // One raw step is about 12 mm at 2 m and grows with z squared.
  CHECK(raw_step_mm(2000) == Approx(12.28).margin(0.05));
  CHECK(raw_step_mm(4000) == Approx(4 * raw_step_mm(2000)));
  CHECK(raw_from_millimetres(2000) - raw_from_millimetres(2000 + raw_step_mm(2000)) ==
        Approx(-1).margin(0.01));
}

TEST_CASE("quantised depth comes in the disparity's steps") {
  const DepthCamera camera;
  SensorSettings s = bare();
  s.quantise = true;
  for (double z : {812.0, 1999.0, 3333.0}) {
    RandomStream random(1);
    const SensorImage seen = measure(wall(camera, z), camera, s, random);
    const double raw = std::nearbyint(raw_from_millimetres(z));
    for (std::size_t i = 0; i < seen.mm.size(); i += 97) {
      CHECK(seen.raw[i] == raw);
      CHECK(seen.mm[i] == std::lround(millimetres_from_raw(raw)));
      CHECK(std::fabs(seen.mm[i] - z) <= raw_step_mm(z) / 2 + 0.5);
    }
  }
}

TEST_CASE("the noise's spread is the model's sigma at every depth") {
  const DepthCamera camera;
  for (NoiseModel model : {NoiseModel::Khoshelham, NoiseModel::Nguyen}) {
    for (double z : {1000.0, 2000.0, 3500.0}) {
      SensorSettings s = bare();
      s.noise_model = model;
      s.noise_scale = 1;
      RandomStream random(11);
      const Stats st = stats_of(measure(wall(camera, z), camera, s, random).mm);
      const double sigma = axial_sigma_mm(model, z);
      INFO("model " << static_cast<int>(model) << " at " << z << " mm: sigma " << sigma);
      CHECK(st.mean == Approx(z).margin(0.1 * sigma + 0.5));
      // Depth rounds to whole mm: that adds 1/12 mm^2 of variance.
      CHECK(std::sqrt(st.sd * st.sd - 1.0 / 12) == Approx(sigma).epsilon(0.05));
    }
  }
  // The published figures: Khoshelham about 3.6 cm at 5 m; Nguyen 1.2 mm + 1.9 mm (z - 0.4 m)^2.
  CHECK(axial_sigma_mm(NoiseModel::Khoshelham, 5000) == Approx(35.6).margin(0.1));
  CHECK(axial_sigma_mm(NoiseModel::Nguyen, 2750) == Approx(1.2 + 1.9 * 2.35 * 2.35));
}

TEST_CASE("noise half smooth: neighbours share it, the spread stays the model's") {
  const DepthCamera camera;
  SensorSettings s = bare();
  s.noise_scale = 1;
  s.noise_smooth_share = 0.9;
  s.noise_cell_px = 8;
  RandomStream random(3);
  const SensorImage seen = measure(wall(camera, 3000), camera, s, random);
  const double sigma = axial_sigma_mm(NoiseModel::Khoshelham, 3000);
  const Stats st = stats_of(seen.mm);
  CHECK(std::sqrt(st.sd * st.sd - 1.0 / 12) == Approx(sigma).epsilon(0.08));
  // Horizontal neighbours: their difference's variance is 2 (1 - rho) sigma^2, far below
  // 2 sigma^2 when most of the noise is smooth.
  double d2 = 0, n = 0;
  for (int row = 0; row < 240; ++row) {
    for (int col = 0; col + 1 < 320; ++col) {
      const double d = seen.mm[static_cast<std::size_t>(row * 320 + col)] -
                       static_cast<double>(seen.mm[static_cast<std::size_t>(row * 320 + col + 1)]);
      d2 += d * d, ++n;
    }
  }
  CHECK(d2 / n < 0.5 * 2 * sigma * sigma);
}

TEST_CASE("the projector's shadow falls on the far side at the width geometry gives") {
  const DepthCamera camera;
  // A tall pole 1.5 m away in front of a wall 3 m away, seen along the middle row.
  DepthHits h = wall(camera, 3000);
  const Volume pole = round_cone({0, -800, 1500}, {0, 800, 1500}, 40, 40);
  cast_solids({pole}, camera, h, 1);
  SensorSettings s = bare();
  s.shadows = true;
  RandomStream random(1);
  const SensorImage seen = measure(h, camera, s, random);
  const int row = 120;
  int right_edge = 0;
  for (int col = 0; col < 320; ++col) {
    if (h.solid[static_cast<std::size_t>(row * 320 + col)] == 1) right_edge = col;
  }
  int dark = 0;
  for (int col = right_edge + 1; col < 320 && !seen.mm[static_cast<std::size_t>(row * 320 + col)];
       ++col) {
    ++dark;
  }
  // Shadow width f b (1/z_near - 1/z_far), a pixel either way for where the edges fall.
  const double expected = camera.focal_px * 75 * (1 / 1500.0 - 1 / 3000.0);
  CHECK(dark == Approx(expected).margin(1.5));
  // Nothing is dark on the pole's other side.
  int left_edge = 320;
  for (int col = 319; col >= 0; --col) {
    if (h.solid[static_cast<std::size_t>(row * 320 + col)] == 1) left_edge = col;
  }
  CHECK(seen.mm[static_cast<std::size_t>(row * 320 + left_edge - 1)] != 0);
}

TEST_CASE("the edge bleed widens a silhouette by its pixels") {
  const DepthCamera camera;
  const Volume ball = round_cone({0, 0, 2000}, {0, 0, 2000}, 150, 150);
  const auto pixels = [&](double bleed) {
    DepthHits h = empty_hits(camera, whole_image(camera), {});
    cast_solids({ball}, camera, h);
    SensorSettings s = bare();
    s.bleed_px = bleed;
    s.bleed_spread_px = 0;
    RandomStream random(2);
    bleed_edges(h, s, random);
    int n = 0;
    for (std::uint16_t z : measure(h, camera, s, random).mm) n += z != 0;
    return n;
  };
  const double radius = camera.focal_px * std::tan(std::asin(150.0 / 2000));
  const int bare_pixels = pixels(0), bled = pixels(1.0);
  CHECK(bare_pixels == Approx(formats::kPi * radius * radius).epsilon(0.03));
  CHECK(bled == Approx(formats::kPi * (radius + 1) * (radius + 1)).epsilon(0.04));
}

TEST_CASE("the generator's distributions: uniform, normal and the smooth field") {
  RandomStream r(42);
  double sum = 0, sum2 = 0, rough = 0, rough2 = 0, u = 0;
  const int n = 200000;
  for (int k = 0; k < n; ++k) {
    const double x = r.normal(), y = r.rough_normal();
    sum += x, sum2 += x * x, rough += y, rough2 += y * y, u += r.unit();
  }
  CHECK(sum / n == Approx(0).margin(0.01));
  CHECK(sum2 / n == Approx(1).epsilon(0.01));
  CHECK(rough / n == Approx(0).margin(0.01));
  CHECK(rough2 / n == Approx(1).epsilon(0.01));
  CHECK(u / n == Approx(0.5).margin(0.003));
  RandomStream f(7);
  const std::vector<float> field = smooth_field(320, 240, 6, f);
  double m = 0, m2 = 0;
  for (float v : field) m += v, m2 += static_cast<double>(v) * v;
  CHECK(m2 / field.size() == Approx(1).epsilon(0.1));
  // The same seed, the same numbers; another stream, others.
  RandomStream a = RandomStream::stream(9, 1, 2), b = RandomStream::stream(9, 1, 2);
  RandomStream c = RandomStream::stream(9, 2, 1);
  const std::uint64_t first = a.next();
  CHECK(first == b.next());
  CHECK(first != c.next());
}
