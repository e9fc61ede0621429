// puppet-train and puppet-run as a user runs them, on the project's own sample.
#include <catch2/catch.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "core/files.h"
#include "inputs/inputs.h"
#include "test_paths.h"

using namespace puppet;
using puppet::test::run_tool;
namespace fs = std::filesystem;

namespace {

// The sample, made once per test process by the project's own generator.
const std::string& sample_dir() {
  static const std::string dir = [] {
    std::string d = test::scratch_dir("cli-sample");
    auto r = run_tool("puppet-make-sample", {d});
    REQUIRE(r.exit_code == 0);
    return d;
  }();
  return dir;
}

void check_same_motion(const formats::Motion& a, const formats::Motion& b, double max_rad,
                       double max_mm) {
  REQUIRE(a.frame_count() == b.frame_count());
  REQUIRE(a.joint_count == b.joint_count);
  double worst_rad = 0, worst_mm = 0;
  for (std::size_t f = 0; f < a.frame_count(); ++f) {
    for (std::size_t j = 0; j < a.joint_count; ++j) {
      worst_rad = std::max(worst_rad, formats::angle_between(a.rotation(f, j), b.rotation(f, j)));
      worst_mm = std::max(worst_mm, formats::norm(a.translation(f, j) - b.translation(f, j)));
    }
  }
  INFO("worst rotation difference " << worst_rad << " rad, translation " << worst_mm << " mm");
  CHECK(worst_rad <= max_rad);
  CHECK(worst_mm <= max_mm);
}

}  // namespace

TEST_CASE("both programs answer --help and --version") {
  for (const char* program : {"puppet-train", "puppet-run"}) {
    auto v = run_tool(program, {"--version"});
    CHECK(v.exit_code == 0);
    CHECK(v.out.find("0.1.0") != std::string::npos);
    auto h = run_tool(program, {"--help"});
    CHECK(h.exit_code == 0);
    CHECK(h.out.find("Usage") != std::string::npos);
  }
}

TEST_CASE("inspect summarises the sample creature as text and JSON") {
  auto text = run_tool("puppet-train", {"inspect", sample_dir() + "/lop.glb"});
  REQUIRE(text.exit_code == 0);
  CHECK(text.out.find("29 joints") != std::string::npos);
  CHECK(text.out.find("Ear3.L") != std::string::npos);
  auto json = run_tool("puppet-train", {"inspect", sample_dir() + "/lop.glb", "--json"});
  REQUIRE(json.exit_code == 0);
  auto j = nlohmann::json::parse(json.out);
  CHECK(j["skeleton"]["joint_count"] == 29);
  std::vector<std::string> clips;
  for (auto& c : j["clips"]) clips.push_back(c["name"]);
  CHECK(clips == std::vector<std::string>{"Idle", "Walk", "EarsRaise", "HeadTilt"});
  CHECK(j["clips"][1]["frames"] == 30);
}

TEST_CASE("glTF clip -> BVH -> glTF keeps the motion") {
  const std::string dir = test::scratch_dir("cli-gltf-bvh");
  const std::string clip = sample_dir() + "/lop.glb#Walk";
  REQUIRE(run_tool("puppet-train", {"convert", clip, dir + "/walk.bvh"}).exit_code == 0);
  REQUIRE(run_tool("puppet-train", {"convert", dir + "/walk.bvh", dir + "/walk.glb"}).exit_code ==
          0);
  REQUIRE(run_tool("puppet-train", {"convert", dir + "/walk.bvh", dir + "/walk.gltf"}).exit_code ==
          0);
  const formats::Character original = formats::load_character(clip);
  const formats::Character via_bvh = formats::load_character(dir + "/walk.bvh");
  const formats::Character back = formats::load_character(dir + "/walk.glb");
  REQUIRE(back.skeleton.size() == original.skeleton.size());
  for (std::size_t j = 0; j < original.skeleton.size(); ++j) {
    CHECK(back.skeleton.joints[j].name == original.skeleton.joints[j].name);
  }
  // BVH keeps 6 decimals of degrees and centimetres; glTF stores float32.
  check_same_motion(original.clips.at(0), via_bvh.clips.at(0), 1e-5, 1e-3);
  check_same_motion(original.clips.at(0), back.clips.at(0), 1e-5, 1e-3);
  // The text form holds the same buffer, base64 in the JSON.
  check_same_motion(back.clips.at(0), formats::load_character(dir + "/walk.gltf").clips.at(0), 0,
                    0);
}

TEST_CASE("recording -> CSV -> recording is exact") {
  const std::string dir = test::scratch_dir("cli-rec-csv");
  const std::string rec = sample_dir() + "/performers/p4.rec";
  REQUIRE(run_tool("puppet-train", {"convert", rec, dir + "/p4.csv"}).exit_code == 0);
  REQUIRE(run_tool("puppet-train", {"convert", dir + "/p4.csv", dir + "/p4.rec"}).exit_code == 0);
  CHECK(formats::read_file(rec) == formats::read_file(dir + "/p4.rec"));
  auto info = run_tool("puppet-train", {"inspect", dir + "/p4.csv", "--json"});
  REQUIRE(info.exit_code == 0);
  auto j = nlohmann::json::parse(info.out);
  CHECK(j["frames"] == 1785);
  CHECK(j["metadata"]["subject"] == "p4");
  CHECK(j["segments"].size() == 18);
}

TEST_CASE("bad input: a message naming file and line, nonzero exit, no output left") {
  const std::string dir = test::scratch_dir("cli-bad");
  REQUIRE(run_tool("puppet-train", {"convert", sample_dir() + "/lop.glb#Walk", dir + "/w.bvh"})
              .exit_code == 0);
  std::string bvh = formats::read_file(dir + "/w.bvh");
  formats::write_file_atomic(dir + "/cut.bvh", bvh.substr(0, bvh.size() / 2));

  auto inspect = run_tool("puppet-train", {"inspect", dir + "/cut.bvh"});
  CHECK(inspect.exit_code == 1);
  CHECK(inspect.err.find(dir + "/cut.bvh:") != std::string::npos);

  auto convert = run_tool("puppet-train", {"convert", dir + "/cut.bvh", dir + "/out.glb"});
  CHECK(convert.exit_code == 1);
  CHECK_FALSE(fs::exists(dir + "/out.glb"));

  auto no_clip =
      run_tool("puppet-train", {"convert", sample_dir() + "/lop.glb#Gallop", dir + "/g.bvh"});
  CHECK(no_clip.exit_code == 1);
  CHECK(no_clip.err.find("no clip named 'Gallop'") != std::string::npos);
  CHECK_FALSE(fs::exists(dir + "/g.bvh"));

  auto several = run_tool("puppet-train", {"convert", sample_dir() + "/lop.glb", dir + "/all.bvh"});
  CHECK(several.exit_code == 1);
  CHECK_FALSE(fs::exists(dir + "/all.bvh"));

  auto unwritable = run_tool("puppet-train", {"convert", sample_dir() + "/performers/p1.rec",
                                              dir + "/no/such/dir/p1.csv"});
  CHECK(unwritable.exit_code == 1);
  CHECK(unwritable.err.find("no/such/dir/p1.csv") != std::string::npos);

  auto missing = run_tool("puppet-train", {"inspect", dir + "/missing.rec"});
  CHECK(missing.exit_code == 1);
  CHECK(missing.err.find("missing.rec") != std::string::npos);

  // Nothing but the files this test wrote itself.
  std::size_t files = 0;
  for ([[maybe_unused]] auto& e : fs::directory_iterator(dir)) ++files;
  CHECK(files == 2);
}
