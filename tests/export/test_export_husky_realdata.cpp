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

TEST_CASE("the Husky's model: the runtime agrees with the trainer, the file is what was checked") {
  formats::Project project;
  const trainer::FitResult& fit = husky_fit(&project);
  const trainer::ExportResult r = trainer::build_model(fit, project);
  for (const std::string& line : trainer::describe_export(r)) std::printf("%s\n", line.c_str());
  REQUIRE(!r.check.channels.empty());
  CHECK(r.check.frames > 10000);
  CHECK(r.check.worst_deg() <= trainer::kExportToleranceDeg);
  REQUIRE(r.check.classes_checked);
  CHECK(r.check.class_agreement() >= trainer::kExportMinClassAgreement);
  CHECK(r.bytes.size() <= 32 * 1024);
  puppet_model_info info;
  REQUIRE(puppet_model_check(r.bytes.data(), r.bytes.size(), &info) == PUPPET_OK);
  CHECK(info.character_joints == fit.data.character.skeleton.size());
  CHECK(info.classes == fit.class_names.size());
  CHECK(info.channels == r.check.channels.size());
  CHECK(info.mirror == 1);
  CHECK(info.workspace_bytes == r.workspace_bytes);

  // Written only when the check passed, and then exactly the bytes checked.
  const std::string path = test::scratch_dir("export_husky_model") + "/husky.puppet";
  if (r.passed) {
    trainer::export_model(fit, project, path);
    CHECK(formats::read_file(path) == std::string(r.bytes.view()));
  } else {
    CHECK_THROWS_AS(trainer::export_model(fit, project, path), trainer::ExportCheckFailed);
    CHECK(!exists(path));
  }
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
