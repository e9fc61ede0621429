// Each importer on a fixture whose every value is known: metres -> mm, MSR's joint remap,
// tracking states, time, labels and segments; and detection by name and by shape.
#include <catch2/catch.hpp>

#include <fstream>

#include "dataset_fixtures.h"
#include "datasets/datasets.h"
#include "datasets/importers.h"
#include "model/joint_sets.h"
#include "test_paths.h"

using namespace puppet::formats;
using puppet::test::Fixture;

namespace {

Recording import_fixture(const Fixture& f, const DatasetOptions& options = {}) {
  Recording r = import_dataset_content(f.name, f.content, options);
  r.validate();
  return r;
}

void check_mm(const Vec3& p, double x, double y, double z) {
  CHECK(p.x == Approx(x).margin(1e-6));
  CHECK(p.y == Approx(y).margin(1e-6));
  CHECK(p.z == Approx(z).margin(1e-6));
}

void write(const std::string& path, const std::string& content) {
  std::ofstream out(path, std::ios::binary);
  out << content;
}

}  // namespace

TEST_CASE("MSR Action3D fixture: remap, millimetres, states, time, labels") {
  Recording r = import_fixture(puppet::test::msr_fixture());
  REQUIRE(r.joints.name == "kinect-v1");
  REQUIRE(r.frames.size() == 2);
  // MSR line 0 is ShoulderLeft, line 12 HandRight, line 19 Head, line 6 HipCenter.
  check_mm(r.frames[0].position_mm[kv1::ShoulderLeft], 10, -10, 2500);
  check_mm(r.frames[0].position_mm[kv1::HandRight], 130, -130, 2500);
  check_mm(r.frames[0].position_mm[kv1::Head], 200, -200, 2500);
  check_mm(r.frames[1].position_mm[kv1::HipCenter], 1070, -70, 2600);
  CHECK(r.frames[0].state[kv1::ShoulderCenter] == TrackingState::Inferred);  // c = 0
  CHECK(r.frames[0].state[kv1::Spine] == TrackingState::Inferred);           // c = 0.25
  CHECK(r.frames[0].state[kv1::Head] == TrackingState::Tracked);
  CHECK(r.frames[1].state[kv1::Head] == TrackingState::NotTracked);  // at the origin
  CHECK(r.frames[1].time_s == Approx(1.0 / 15));
  CHECK(r.metadata.at("class") == "high arm wave");
  CHECK(r.metadata.at("action_id") == "1");
  CHECK(r.metadata.at("subject") == "2");
  CHECK(r.metadata.at("repetition") == "3");
  CHECK(r.metadata.at("fps_nominal") == "15");
  CHECK(r.metadata.at("units_original") == "m");
  CHECK(r.metadata.at("dataset") == "MSR Action3D");
  CHECK(r.metadata.at("source") == "a01_s02_e03_skeleton3D.txt");
  REQUIRE(r.segments.size() == 1);
  CHECK(r.segments[0].label == "high arm wave");
  CHECK(r.segments[0].last_frame == 1);
}

TEST_CASE("UTKinect fixture: duplicates, frame-number time, segments from actionLabel.txt") {
  Fixture f = puppet::test::utkinect_fixture();
  std::string dir = puppet::test::scratch_dir("datasets_utkinect");
  write(dir + "/" + f.name, f.content);
  write(dir + "/actionLabel.txt", puppet::test::utkinect_labels());
  Recording r = import_dataset(dir + "/" + f.name);
  r.validate();
  REQUIRE(r.frames.size() == 3);
  CHECK(r.metadata.at("duplicates_dropped") == "1");
  CHECK(r.frames[0].time_s == Approx(10.0 / 30));
  CHECK(r.frames[1].time_s == Approx(12.0 / 30));
  CHECK(r.frames[2].time_s == Approx(15.0 / 30));
  check_mm(r.frames[1].position_mm[kv1::Head], 300, 12, 2030);  // the first row numbered 12
  CHECK(r.frames[1].state[kv1::Head] == TrackingState::Tracked);
  check_mm(r.frames[0].position_mm[kv1::HipCenter], 0, 10, 2000);
  CHECK(r.metadata.at("subject") == "1");
  CHECK(r.metadata.at("repetition") == "1");
  CHECK(r.metadata.at("labels") == "actionLabel.txt");
  CHECK(r.metadata.at("labels_skipped") == "carry (NaN), sitDown (no rows)");
  REQUIRE(r.segments.size() == 2);
  CHECK(r.segments[0].label == "walk");
  CHECK(r.segments[0].first_frame == 0);
  CHECK(r.segments[0].last_frame == 1);
  CHECK(r.segments[1].label == "throw");
  CHECK(r.segments[1].first_frame == 2);
  CHECK(r.segments[1].last_frame == 2);

  SECTION("without actionLabel.txt: no segments, and the metadata says so") {
    Recording bare = datasets::read_utkinect(f.name, f.content, std::nullopt);
    CHECK(bare.segments.empty());
    CHECK(bare.metadata.at("labels").find("no actionLabel.txt") != std::string::npos);
  }
}

TEST_CASE("MSRC-12 fixture: leading untracked row kept, w -> state, microseconds") {
  Recording r = import_fixture(puppet::test::msrc12_fixture());
  REQUIRE(r.frames.size() == 3);
  CHECK(r.frames[0].time_s == 0);
  CHECK(r.frames[1].time_s == Approx(0.033));
  CHECK(r.frames[2].time_s == Approx(0.066));
  for (TrackingState s : r.frames[0].state) CHECK(s == TrackingState::NotTracked);
  CHECK(r.frames[1].state[3] == TrackingState::NotTracked);
  CHECK(r.frames[1].state[4] == TrackingState::Tracked);
  check_mm(r.frames[2].position_mm[kv1::HandRight], 110, 2500, 2000);
  CHECK(r.metadata.at("frames_without_user") == "1");
  CHECK(r.metadata.at("class") == "Start system / lift outstretched arms");
  CHECK(r.metadata.at("action_id") == "1");
  CHECK(r.metadata.at("subject") == "6");
  CHECK(r.metadata.at("fps_nominal") == "30");
  REQUIRE(r.segments.size() == 1);
}

TEST_CASE("Labanotation fixture: Kinect v2 joints, ticks relative to the first frame") {
  Recording r = import_fixture(puppet::test::labanotation_fixture());
  REQUIRE(r.joints.name == "kinect-v2");
  REQUIRE(r.frames.size() == 2);
  CHECK(r.frames[0].time_s == 0);
  CHECK(r.frames[1].time_s == Approx(0.0333));
  check_mm(r.frames[1].position_mm[kv2::ThumbRight], 280, 100, 1500);
  check_mm(r.frames[0].position_mm[kv2::SpineBase], -200, 0, 1500);
  CHECK(r.frames[0].state[kv2::SpineBase] == TrackingState::NotTracked);
  CHECK(r.frames[0].state[kv2::SpineMid] == TrackingState::Inferred);
  CHECK(r.frames[0].state[kv2::Neck] == TrackingState::Tracked);
  CHECK(r.metadata.at("class") == "wave hand");
  CHECK(r.metadata.at("action_id") == "1");
  CHECK(r.metadata.count("subject") == 0);
}

TEST_CASE("NTU fixture: body by first appearance, empty frames, labels from the name") {
  Fixture f = puppet::test::ntu_fixture();
  Recording r = import_fixture(f);
  REQUIRE(r.joints.name == "kinect-v2");
  REQUIRE(r.frames.size() == 3);
  CHECK(r.metadata.at("ntu_bodies") == "2");
  CHECK(r.metadata.at("ntu_body_id") == "7");
  check_mm(r.frames[0].position_mm[kv2::Head], 30, 700, 3000);
  check_mm(r.frames[1].position_mm[kv2::Head], 1030, 700, 3000);  // body 7, listed second
  CHECK(r.frames[1].state[kv2::SpineBase] == TrackingState::Tracked);
  for (TrackingState s : r.frames[2].state) CHECK(s == TrackingState::NotTracked);
  CHECK(r.frames[2].time_s == Approx(2.0 / 30));
  CHECK(r.metadata.at("ntu_setup") == "1");
  CHECK(r.metadata.at("ntu_camera") == "2");
  CHECK(r.metadata.at("subject") == "3");
  CHECK(r.metadata.at("repetition") == "4");
  CHECK(r.metadata.at("action_id") == "5");
  CHECK(r.metadata.at("class") == "drop");

  DatasetOptions second;
  second.ntu_body = 1;
  Recording other = import_fixture(f, second);
  CHECK(other.metadata.at("ntu_body_id") == "9");
  for (TrackingState s : other.frames[0].state) CHECK(s == TrackingState::NotTracked);
  check_mm(other.frames[1].position_mm[kv2::Head], 1030, 900, 3000);
  CHECK(other.frames[1].state[kv2::SpineBase] == TrackingState::Inferred);

  DatasetOptions third;
  third.ntu_body = 2;
  CHECK_THROWS_AS(import_dataset_content(f.name, f.content, third), FormatError);
}

TEST_CASE("Detection by name and by shape") {
  using puppet::test::Fixture;
  const std::pair<Fixture, Dataset> cases[] = {
      {puppet::test::msr_fixture(), Dataset::MsrAction3D},
      {puppet::test::utkinect_fixture(), Dataset::UTKinect},
      {puppet::test::msrc12_fixture(), Dataset::Msrc12},
      {puppet::test::labanotation_fixture(), Dataset::KinectV2Labanotation},
      {puppet::test::ntu_fixture(), Dataset::NtuRgbd}};
  for (const auto& [fixture, dataset] : cases) {
    INFO(fixture.name);
    CHECK(detect_dataset(fixture.name, fixture.content) == dataset);
    CHECK(detect_dataset("renamed.dat", fixture.content) == dataset);  // shape alone
    CHECK(detect_dataset(fixture.name, "garbage") == dataset);         // name alone
    // A renamed file imports; labels from the name are then absent, and say so.
    Recording r = import_dataset_content("dir/renamed.dat", fixture.content);
    r.validate();
    CHECK(r.metadata.at("source") == "renamed.dat");
    CHECK(r.metadata.count("class") == 0);
    CHECK(r.metadata.count("labels") == 1);
  }
  CHECK_FALSE(detect_dataset("notes.txt", "hello world\n").has_value());
  CHECK_FALSE(detect_dataset("empty.txt", "").has_value());
  // A strong shape of another dataset wins over a misleading name.
  CHECK(detect_dataset("a01_s01_e01_skeleton3D.txt", puppet::test::msrc12_fixture().content) ==
        Dataset::Msrc12);
  try {
    import_dataset_content("notes.txt", "hello world\n");
    FAIL("expected a FormatError");
  } catch (const FormatError& e) {
    CHECK(std::string(e.what()).find("not a known Kinect dataset file") != std::string::npos);
  }
  DatasetOptions forced;
  forced.force = Dataset::NtuRgbd;
  CHECK_THROWS_AS(import_dataset_content("x.txt", puppet::test::msr_fixture().content, forced),
                  FormatError);
  CHECK(std::string(dataset_name(Dataset::KinectV2Labanotation)) == "Kinect v2 LabanotationSuite");
}
