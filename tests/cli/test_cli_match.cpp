// `puppet-train match` run as a user runs it, on the project-made critter: --svg writes the
// picture without changing what is printed, and a path that cannot be written is refused
// with its name before anything is printed, leaving no file behind.
#include <catch2/catch.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "cli_runner.h"
#include "core/files.h"
#include "svg_structure.h"
#include "test_paths.h"
#include "tiny_project.h"

using namespace puppet;
namespace fs = std::filesystem;

namespace {

// Names of the files in a directory, to see that nothing was left behind.
std::set<std::string> listing(const std::string& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

}  // namespace

TEST_CASE("match --svg writes the picture and prints the same table and JSON as without it") {
  const test::TinyProject tiny = test::make_tiny_project(test::scratch_dir("cli_match"));
  const std::vector<std::string> base{"match", "--character", tiny.character};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = base;
    args.insert(args.end(), extra.begin(), extra.end());
    return test::run_tool("puppet-train", args);
  };
  const test::RunResult table = with({});
  REQUIRE(table.exit_code == 0);
  const std::string svg = tiny.dir + "/match.svg";
  const test::RunResult drawn = with({"--svg", svg});
  INFO(drawn.err);
  REQUIRE(drawn.exit_code == 0);
  CHECK(drawn.out == table.out);
  CHECK(drawn.err.empty());

  const test::RunResult json = with({"--json"});
  REQUIRE(json.exit_code == 0);
  const std::string svg2 = tiny.dir + "/match-json.svg";
  const test::RunResult json_drawn = with({"--json", "--svg", svg2});
  REQUIRE(json_drawn.exit_code == 0);
  CHECK(json_drawn.out == json.out);
  CHECK(formats::read_file(svg2) == formats::read_file(svg));

  // One curve per matched pair of the JSON, titled by its names; the title names both files.
  const test::XmlElement root = test::parse_xml(formats::read_file(svg));
  CHECK(root.name == "svg");
  CHECK_FALSE(root.attr("viewBox").empty());
  std::set<std::string> pairs;
  for (const auto& row : nlohmann::json::parse(json.out)) {
    if (!row["user"].is_null() && !row["character"].is_null()) {
      pairs.insert(row["user"].get<std::string>() + " → " + row["character"].get<std::string>());
    }
  }
  REQUIRE(pairs.size() >= 8);
  std::set<std::string> curves;
  for (const test::XmlElement* p : root.group("pairs")->all("path")) {
    const std::string t = p->all("title").at(0)->text;
    curves.insert(t.substr(0, t.find(':')));
  }
  CHECK(curves == pairs);
  CHECK(root.all("title").at(0)->text == "joint match: kinect-v1 → critter.bvh");
  CHECK(listing(tiny.dir).count("match.svg") == 1);
}

TEST_CASE("match --svg to a path that cannot be written: exit 1, the path named, no file") {
  const test::TinyProject tiny = test::make_tiny_project(test::scratch_dir("cli_match_bad"));
  const std::set<std::string> before = listing(tiny.dir);

  const std::string missing = tiny.dir + "/no/such/dir/match.svg";
  const test::RunResult r =
      test::run_tool("puppet-train", {"match", "--character", tiny.character, "--svg", missing});
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("puppet-train: " + missing + ": cannot create output"));
  CHECK(r.out.empty());  // refused before the table
  CHECK_FALSE(fs::exists(missing));

  // A directory in the way: the rename fails, the directory stays, no temporary is left.
  const std::string dir = tiny.dir + "/taken.svg";
  fs::create_directory(dir);
  const test::RunResult d =
      test::run_tool("puppet-train", {"match", "--character", tiny.character, "--svg", dir});
  CHECK(d.exit_code == 1);
  CHECK_THAT(d.err, Catch::Contains(dir + ": cannot rename into place"));
  CHECK(fs::is_directory(dir));
  CHECK(fs::is_empty(dir));
  std::set<std::string> after = listing(tiny.dir);
  after.erase("taken.svg");
  CHECK(after == before);
}
