// The export on the real project of the fit issue (tests/training/husky_project.h): the
// fitted Husky quantised into a model, the runtime run on every training frame against the
// trainer's double path, the file written only when that check passes.
#include <catch2/catch.hpp>

#include <cstdio>
#include <fstream>

#include "core/files.h"
#include "export/export_model.h"
#include "husky_project.h"
#include "project/project.h"
#include "puppet/puppet.h"
#include "test_paths.h"
#include "training/fit_project.h"

using namespace puppet;

namespace {

bool exists(const std::string& path) {
  return std::ifstream(path).good();
}

const trainer::FitResult& husky_fit(formats::Project* project_out) {
  static formats::Project project;
  static const trainer::FitResult fit = [] {
    const std::string dir = test::scratch_dir("export_husky");
    project = formats::read_project(test::write_husky_project(dir).project);
    trainer::FitOptions options;
    options.evaluate = false;  // the classifier's evaluation is the fit tests' business
    return trainer::fit_project(project, options);
  }();
  *project_out = project;
  return fit;
}

}  // namespace

TEST_CASE("the Husky's model: written, opened by the runtime, within the tolerance") {
  formats::Project project;
  const trainer::FitResult& fit = husky_fit(&project);
  const std::string path = test::scratch_dir("export_husky_model") + "/husky.puppet";
  const trainer::ExportResult r = trainer::build_model(fit, project);
  for (const std::string& line : trainer::describe_export(r, trainer::kExportToleranceDeg)) {
    std::printf("%s\n", line.c_str());
  }
  REQUIRE(r.passed);
  trainer::export_model(fit, project, path);
  REQUIRE(!r.check.channels.empty());
  CHECK(r.check.worst_deg() <= trainer::kExportToleranceDeg);
  CHECK(r.check.frames > 1000);

  // The file is the bytes checked, and the runtime opens it.
  const std::string file = formats::read_file(path);
  REQUIRE(file.size() == r.bytes.size());
  CHECK(file == std::string(r.bytes.view()));
  puppet_model_info info;
  REQUIRE(puppet_model_check(r.bytes.data(), r.bytes.size(), &info) == PUPPET_OK);
  CHECK(info.character_joints == fit.data.character.skeleton.size());
  CHECK(info.classes == fit.class_names.size());
  CHECK(info.channels == r.check.channels.size());
  CHECK(info.mirror == 1);
  CHECK(info.workspace_bytes == r.workspace_bytes);
}

TEST_CASE("a check beyond the tolerance writes nothing, and keeps an older model") {
  formats::Project project;
  const trainer::FitResult& fit = husky_fit(&project);
  const std::string dir = test::scratch_dir("export_husky_refused");
  trainer::ExportOptions impossible;
  impossible.tolerance_deg = -1;  // no difference is below it: the check must fail
  CHECK_THROWS_AS(trainer::export_model(fit, project, dir + "/new.puppet", impossible),
                  trainer::ExportCheckFailed);
  CHECK(!exists(dir + "/new.puppet"));

  formats::write_file_atomic(dir + "/old.puppet", "an older model");
  CHECK_THROWS_AS(trainer::export_model(fit, project, dir + "/old.puppet", impossible),
                  trainer::ExportCheckFailed);
  CHECK(formats::read_file(dir + "/old.puppet") == "an older model");
}
