// Every real BVH file in ../shared/data: structure, frame counts and rates as
// bvh/SOURCES.md and characters/SOURCES.md describe them (checked against the files: the
// expectations below are what the files hold), and a BVH -> BVH round trip.
// test_bvh_realdata_fk.cpp checks the bodies' heights and units.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <map>

#include "bvh/bvh.h"
#include "bvh_test_support.h"
#include "test_paths.h"

using namespace puppet::formats;
using puppet::test::shared_data;
namespace fs = std::filesystem;

namespace {

struct Expected {
  std::size_t joints, end_sites, channels;
  double fps;
  std::size_t min_frames, max_frames;
  double scale_to_mm;
};

std::vector<std::string> bvh_files_in(const std::string& relative) {
  std::vector<std::string> out;
  for (const auto& entry : fs::directory_iterator(shared_data(relative))) {
    if (entry.path().extension() == ".bvh") out.push_back(entry.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// Frame counts SOURCES.md gives per file (dataset-1, CMU, dog) or per class (dataset-2).
const std::map<std::string, std::pair<std::size_t, std::size_t>>& documented_frames() {
  static const std::map<std::string, std::pair<std::size_t, std::size_t>> table = {
      {"dataset-1_walk_normal_001", {195, 195}},
      {"dataset-1_walk_tired_001", {247, 247}},
      {"dataset-1_run_normal_001", {24, 24}},
      {"dataset-1_bow_normal_001", {138, 138}},
      {"dataset-1_bye_normal_001", {111, 111}},
      {"dataset-1_byebye_normal_001", {121, 121}},
      {"dataset-1_call_normal_001", {171, 171}},
      {"dataset-1_respond_normal_001", {106, 106}},
      {"dataset-1_kick_normal_001", {358, 358}},
      {"dataset-1_punch_normal_001", {224, 224}},
      {"dataset-2_walk", {265, 280}},
      {"dataset-2_run", {68, 75}},
      {"dataset-2_wave-both-hands", {201, 226}},
      {"dataset-2_wave-left-hand", {197, 212}},
      {"dataset-2_wave-right-hand", {187, 207}},
      {"dataset-2_raise-up-both-hands", {51, 57}},
      {"dataset-2_raise-up-left-hand", {53, 58}},
      {"dataset-2_raise-up-right-hand", {58, 59}},
      {"131_01", {994, 994}},
      {"scaled_131_03", {1248, 1248}},
      {"D1_001_KAN01_001", {1531, 1531}},
      {"D1_003_KAN01_001", {952, 952}},
      {"D1_007_KAN01_001", {593, 593}},
      {"D1_009_KAN01_001", {548, 548}},
      {"D1_010_KAN01_002", {155, 155}},
      {"D1_010_KAN01_004", {360, 360}},
      {"D1_ex04_KAN02_003", {498, 498}},
  };
  return table;
}

std::pair<std::size_t, std::size_t> frames_for(const std::string& stem) {
  const auto& table = documented_frames();
  auto exact = table.find(stem);
  if (exact != table.end()) return exact->second;
  const std::string cls = stem.substr(0, stem.find("_normal_"));  // dataset-2 classes
  auto by_class = table.find(cls);
  INFO("no documented frame count for " << stem);
  REQUIRE(by_class != table.end());
  return by_class->second;
}

// CMU units: 1 unit = 0.056444 m (SOURCES.md), so 56.444 mm.
constexpr double kCmuUnitMm = 56.444;

Expected expected_for(const std::string& path) {
  const std::string stem = fs::path(path).stem().string();
  const auto frames = frames_for(stem);
  if (path.find("bandai-namco") != std::string::npos) {
    return {22, 5, 132, 30, frames.first, frames.second, 10};
  }
  if (path.find("cmu") != std::string::npos) {
    return {31, 7, 96, 120, frames.first, frames.second, stem == "131_01" ? kCmuUnitMm : 1000};
  }
  return {21, 6, 66, 60, frames.first, frames.second, 10};  // dog-mocap
}

std::vector<std::string> all_real_files() {
  std::vector<std::string> files = bvh_files_in("bvh/bandai-namco");
  for (const char* dir : {"bvh/cmu", "characters/dog-mocap"}) {
    for (auto& f : bvh_files_in(dir)) files.push_back(f);
  }
  return files;
}

}  // namespace

TEST_CASE("bvh realdata: every file reads with the documented structure and timing") {
  const auto files = all_real_files();
  // 26 Bandai Namco clips (dataset-2 holds _001 and _002 of each class), 2 CMU, 7 dog.
  REQUIRE(files.size() == 35);
  for (const std::string& path : files) {
    INFO(path);
    const Expected e = expected_for(path);
    const BvhFile f = read_bvh(path, {e.scale_to_mm});
    REQUIRE_NOTHROW(f.skeleton.validate());
    std::size_t end_sites = 0;
    for (const auto& j : f.skeleton.joints) end_sites += j.is_end_site ? 1 : 0;
    CHECK(f.skeleton.size() - end_sites == e.joints);
    CHECK(end_sites == e.end_sites);
    CHECK(f.total_channels() == e.channels);
    CHECK(1 / f.frame_time_s == Approx(e.fps).epsilon(1e-4));
    CHECK(f.frame_count >= e.min_frames);
    CHECK(f.frame_count <= e.max_frames);
    std::printf("%-50s %2zu joints + %zu end sites, %3zu channels, %5zu frames, %.4f fps\n",
                fs::path(path).filename().string().c_str(), f.skeleton.size() - end_sites,
                end_sites, f.total_channels(), f.frame_count, 1 / f.frame_time_s);
  }
}

TEST_CASE("bvh realdata: the documented hierarchies and channel orders") {
  using C = BvhChannel;
  const BvhFile bandai = read_bvh(shared_data("bvh/bandai-namco/dataset-1_walk_normal_001.bvh"));
  const Skeleton& b = bandai.skeleton;
  auto parent_name = [](const Skeleton& s, const char* joint) {
    const int j = s.find(joint);
    REQUIRE(j >= 0);
    return s.joints[j].parent < 0 ? std::string("-") : s.joints[s.joints[j].parent].name;
  };
  CHECK(parent_name(b, "joint_Root") == "-");
  CHECK(parent_name(b, "Hips") == "joint_Root");
  CHECK(parent_name(b, "Head") == "Neck");
  CHECK(parent_name(b, "Shoulder_L") == "Chest");
  CHECK(parent_name(b, "Hand_R") == "LowerArm_R");
  CHECK(parent_name(b, "Toes_L") == "Foot_L");
  CHECK(b.joints[b.find("Spine")].offset.x == Approx(157.357));  // along local +X, mm
  const std::vector<C> bandai_order{C::Xposition, C::Yposition, C::Zposition,
                                    C::Zrotation, C::Xrotation, C::Yrotation};
  for (const auto& list : bandai.channels) CHECK((list.empty() || list == bandai_order));

  const BvhFile cmu = read_bvh(shared_data("bvh/cmu/131_01.bvh"), {kCmuUnitMm});
  CHECK(cmu.channels[0] == std::vector<C>{C::Xposition, C::Yposition, C::Zposition, C::Zrotation,
                                          C::Yrotation, C::Xrotation});
  // SOURCES.md says every other joint is "Zrotation Yrotation Xrotation"; the files hold
  // that for 18 joints, and "Zrotation Xrotation Yrotation" for the 12 of the arms.
  const std::vector<C> zyx{C::Zrotation, C::Yrotation, C::Xrotation};
  const std::vector<C> zxy{C::Zrotation, C::Xrotation, C::Yrotation};
  CHECK(cmu.channels[cmu.skeleton.find("LeftKnee")] == zyx);
  CHECK(std::count(cmu.channels.begin(), cmu.channels.end(), zyx) == 18);
  CHECK(std::count(cmu.channels.begin(), cmu.channels.end(), zxy) == 12);
  for (const char* arm :
       {"LeftShoulder", "LeftElbow", "LeftWrist", "lhand", "LFingers", "LThumb", "RightShoulder",
        "RightElbow", "RightWrist", "rhand", "RFingers", "RThumb"}) {
    CHECK(cmu.channels[cmu.skeleton.find(arm)] == zxy);
  }
  CHECK(parent_name(cmu.skeleton, "RThumb") == "RightWrist");
  CHECK(parent_name(cmu.skeleton, "RFingers") == "rhand");

  const BvhFile dog = read_bvh(shared_data("characters/dog-mocap/D1_007_KAN01_001.bvh"));
  CHECK(dog.skeleton.joints[0].offset.z == Approx(-4725.5));  // the non-zero root OFFSET
  CHECK(parent_name(dog.skeleton, "Tail1") == "Tail");
  CHECK(parent_name(dog.skeleton, "Tail") == "Hips");
  CHECK(parent_name(dog.skeleton, "LeftHand") == "LeftForeArm");
  CHECK(dog.channels[dog.skeleton.find("Tail")] ==
        std::vector<C>{C::Zrotation, C::Xrotation, C::Yrotation});
}

TEST_CASE("bvh realdata: every file round-trips BVH -> BVH at 6 decimals") {
  for (const std::string& path : all_real_files()) {
    INFO(path);
    const BvhFile f = read_bvh(path, {expected_for(path).scale_to_mm});
    puppet::test::round_trip(f, 6);
  }
}
