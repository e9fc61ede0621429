// UserAnglesJob against the trainer's double path on every frame of the real Kinect v1
// recordings in ../shared/data (MSR Action3D and UTKinect), positions rounded to whole mm
// (what the runtime receives) and given to both.
#include <catch2/catch.hpp>

#include <filesystem>

#include "inputs/inputs.h"
#include "test_paths.h"
#include "user_angle_reference.h"

using namespace puppet;

namespace {

void compare_folder(const std::string& folder, const std::string& must_contain) {
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(test::shared_data(folder))) {
    const std::string name = entry.path().filename().string();
    if (name.find(must_contain) != std::string::npos) files.push_back(entry.path().string());
  }
  std::sort(files.begin(), files.end());
  REQUIRE(!files.empty());
  test::UserAngleErrors errors;
  long long id = 0;
  for (const std::string& file : files) {
    const formats::Recording recording = formats::load_user_frames(file);
    REQUIRE(recording.joints.names.size() == rt::kUserJointCount);
    for (const formats::UserFrame& frame : recording.frames) {
      std::vector<Eigen::Vector3d> p;
      for (const formats::Vec3& v : frame.position_mm) p.emplace_back(v.x, v.y, v.z);
      errors.add(test::to_mm(p), id++);
    }
  }
  std::printf("%s: %zu files\n", folder.c_str(), files.size());
  errors.print();
  CHECK(errors.frames() > 1000);
  CHECK(errors.worst() <= puppet::test::kUserAngleGoalMicroDegrees);
}

}  // namespace

TEST_CASE("user angles on MSR Action3D match the trainer's") {
  compare_folder("kinect-skeleton/msr-action3d", "_skeleton3D.txt");
}

TEST_CASE("user angles on UTKinect match the trainer's") {
  compare_folder("kinect-skeleton/utkinect", "joints_");
}
