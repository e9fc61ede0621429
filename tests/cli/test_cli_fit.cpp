// `puppet-train fit` and `eval` run as a user runs them, on the project-made tiny project:
// the summary, the report files, the exit codes, and a bad project refused with its line.
#include <catch2/catch.hpp>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "core/files.h"
#include "test_paths.h"
#include "tiny_project.h"

using namespace puppet;

TEST_CASE("puppet-train fit writes the summary and the report") {
  const test::TinyProject tiny = test::make_tiny_project(test::scratch_dir("cli_fit"));
  formats::write_file_atomic(tiny.dir + "/tiny.toml", tiny.toml);
  const test::RunResult r = test::run_tool(
      "puppet-train", {"fit", tiny.dir + "/tiny.toml", "--report", tiny.dir + "/report"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("EarL.x") && Catch::Contains("classifier: 2 classes"));
  CHECK(r.err.empty());  // no progress lines when stderr is not a terminal
  const nlohmann::json report =
      nlohmann::json::parse(formats::read_file(tiny.dir + "/report/report.json"));
  bool ear = false;
  for (const auto& c : report["regression"]["channels"]) ear = ear || c["channel"] == "EarL.x";
  CHECK(ear);
  CHECK(report["classifier"]["support_vectors"].get<int>() > 0);
  CHECK_THAT(formats::read_file(tiny.dir + "/report/report.html"), Catch::Contains("EarL.x"));
}

TEST_CASE("puppet-train eval prints the accuracy beside the baselines") {
  const test::TinyProject tiny = test::make_tiny_project(test::scratch_dir("cli_eval"));
  formats::write_file_atomic(tiny.dir + "/tiny.toml", tiny.toml);
  const test::RunResult r = test::run_tool("puppet-train", {"eval", tiny.dir + "/tiny.toml"});
  INFO(r.out << r.err);
  REQUIRE(r.exit_code == 0);
  CHECK_THAT(r.out, Catch::Contains("per frame") && Catch::Contains("nearest") &&
                        Catch::Contains("linear") && Catch::Contains("recall"));
}

TEST_CASE("a bad project exits 1 with the file, line and key, and writes no report") {
  const test::TinyProject tiny = test::make_tiny_project(test::scratch_dir("cli_fit_bad"));
  std::string toml = tiny.toml;
  toml.replace(toml.find("raise.rec\"\ncharacter"), 9, "nope.rec");
  formats::write_file_atomic(tiny.dir + "/bad.toml", toml);
  const test::RunResult r = test::run_tool(
      "puppet-train", {"fit", tiny.dir + "/bad.toml", "--report", tiny.dir + "/report"});
  CHECK(r.exit_code == 1);
  CHECK_THAT(r.err, Catch::Contains("bad.toml:8: pair[0].user: file 'nope.rec' does not exist"));
  CHECK(!std::filesystem::exists(tiny.dir + "/report/report.json"));
}
