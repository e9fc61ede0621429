// All 46 MSR Action3D depth files in ../shared/data/depth/msr-action3d, checked against
// SOURCES.md: frame counts, 320x240, the body-pixel count per frame and the value range.
#include <catch2/catch.hpp>

#include <algorithm>
#include <map>

#include "core/files.h"
#include "depth/depth_maps.h"
#include "test_paths.h"

using namespace puppet::formats;

namespace {

// From SOURCES.md (depth = skeleton for all 46 pairs).
const std::map<std::string, std::size_t> kFrames = {
    {"a01_s01_e01", 54}, {"a01_s01_e02", 43}, {"a01_s02_e01", 55}, {"a01_s02_e02", 31},
    {"a01_s03_e01", 45}, {"a01_s03_e02", 33}, {"a02_s01_e01", 34}, {"a02_s01_e02", 39},
    {"a02_s02_e01", 44}, {"a02_s02_e02", 41}, {"a02_s03_e01", 38}, {"a05_s01_e01", 44},
    {"a05_s01_e02", 76}, {"a05_s02_e01", 44}, {"a05_s02_e02", 37}, {"a05_s03_e01", 34},
    {"a05_s03_e02", 37}, {"a10_s01_e01", 36}, {"a10_s01_e02", 29}, {"a10_s02_e01", 29},
    {"a10_s02_e02", 25}, {"a10_s03_e01", 37}, {"a10_s03_e02", 35}, {"a11_s01_e01", 44},
    {"a11_s01_e02", 43}, {"a11_s02_e01", 40}, {"a11_s02_e02", 36}, {"a11_s03_e01", 41},
    {"a11_s03_e02", 44}, {"a13_s01_e01", 41}, {"a13_s01_e02", 42}, {"a13_s02_e01", 43},
    {"a13_s02_e02", 30}, {"a13_s03_e01", 44}, {"a13_s03_e02", 52}, {"a14_s01_e01", 46},
    {"a14_s01_e02", 35}, {"a14_s02_e01", 32}, {"a14_s02_e02", 28}, {"a14_s03_e02", 28},
    {"a16_s01_e01", 49}, {"a16_s01_e02", 48}, {"a16_s02_e01", 42}, {"a16_s02_e02", 55},
    {"a16_s03_e01", 42}, {"a16_s03_e02", 47}};

const std::map<std::string, std::string> kActions = {
    {"01", "high arm wave"}, {"02", "horizontal arm wave"},
    {"05", "forward punch"}, {"10", "hand clap"},
    {"11", "two hand wave"}, {"13", "bend"},
    {"14", "forward kick"},  {"16", "jogging"}};

}  // namespace

TEST_CASE("every MSR Action3D depth file") {
  REQUIRE(kFrames.size() == 46);
  std::size_t total_frames = 0, total_body = 0, min_body = SIZE_MAX, max_body = 0;
  std::uint16_t lo = 0xFFFF, hi = 0;
  for (const auto& [stem, frames] : kFrames) {
    const std::string path =
        puppet::test::shared_data("depth/msr-action3d/" + stem + "_sdepth.mat");
    INFO(path);
    REQUIRE(looks_like_mat_v5(read_file(path).substr(0, 128)));
    const DepthSequence d = read_msr_depth_mat(path);
    REQUIRE(d.width == 320);
    REQUIRE(d.height == 240);
    REQUIRE(d.frame_count() == frames);
    CHECK(d.fps == 15);
    CHECK(d.metadata.at("variable") == "depth");
    CHECK(d.metadata.at("class") == kActions.at(stem.substr(1, 2)));
    CHECK(d.metadata.at("subject") == std::to_string(std::stoi(stem.substr(5, 2))));
    CHECK(d.metadata.at("repetition") == std::to_string(std::stoi(stem.substr(9, 2))));
    total_frames += frames;
    const std::size_t plane = d.width * d.height;
    for (std::size_t f = 0; f < frames; ++f) {
      std::size_t body = 0;
      for (std::size_t i = f * plane; i < (f + 1) * plane; ++i) {
        const std::uint16_t v = d.values[i];
        if (v == 0) continue;
        ++body;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
      total_body += body;
      min_body = std::min(min_body, body);
      max_body = std::max(max_body, body);
      INFO("frame " << f << ": " << body << " body pixels");
      // SOURCES.md says about 7,000-7,700; bending frames (a13) dip to about 3,100.
      CHECK(body >= 2500);
      CHECK(body <= 15000);
    }
  }
  WARN("body pixels per frame " << min_body << ".." << max_body << ", values " << lo << ".." << hi
                                << ", " << total_frames << " frames");
  CHECK(total_frames == 1872);
  const double mean_body = static_cast<double>(total_body) / static_cast<double>(total_frames);
  WARN("mean body pixels per frame " << mean_body);
  CHECK(mean_body > 6000);
  CHECK(mean_body < 8000);
  CHECK(lo == 332);
  CHECK(hi == 579);
}

TEST_CASE("the person is in the image's middle, upright (row 0 is the top)") {
  // a01_s01_e01 frame 0: a standing person's silhouette is taller than wide, and centred
  // in x; the head (smallest row with body pixels) is in the top half.
  const DepthSequence d =
      read_msr_depth_mat(puppet::test::shared_data("depth/msr-action3d/a01_s01_e01_sdepth.mat"));
  std::size_t top = d.height, bottom = 0, left = d.width, right = 0;
  for (std::size_t r = 0; r < d.height; ++r)
    for (std::size_t c = 0; c < d.width; ++c)
      if (d.values[r * d.width + c] != 0) {
        top = std::min(top, r);
        bottom = std::max(bottom, r);
        left = std::min(left, c);
        right = std::max(right, c);
      }
  WARN("frame 0 silhouette rows " << top << ".." << bottom << ", cols " << left << ".." << right);
  CHECK(bottom - top > right - left);
  CHECK(top < d.height / 2);
  CHECK(left < d.width / 2);
  CHECK(right > d.width / 2);
}
