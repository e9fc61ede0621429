// Every recording in ../shared/data/kinect-skeleton, checked against what SOURCES.md says of
// it (frame counts, joint sets, labels), plus the axis check: in right-arm actions the
// user's right-side joints move and lie at the larger X, which a wrong joint remap (or a
// mirrored axis) would break.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/files.h"
#include "datasets/datasets.h"
#include "model/joint_sets.h"
#include "test_paths.h"

using namespace puppet::formats;
namespace fs = std::filesystem;

namespace {

std::string root() {
  return puppet::test::shared_data("kinect-skeleton");
}

std::vector<std::string> files_in(const std::string& folder) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(root() + "/" + folder)) {
    if (e.is_regular_file()) out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string name_of(const std::string& path) {
  return fs::path(path).filename().string();
}

// Lines with content, counted independently of the importers.
std::vector<std::string> content_lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  std::string l;
  while (std::getline(in, l)) {
    if (l.find_first_not_of(" \t\r") != std::string::npos) lines.push_back(l);
  }
  return lines;
}

Recording load(const std::string& path, Dataset expected) {
  INFO(path);
  std::string content = read_file(path);
  CHECK(detect_dataset(path, content) == expected);
  CHECK(detect_dataset("renamed.bin", content) == expected);
  Recording r = import_dataset(path);
  r.validate();
  CHECK(r.metadata.at("source") == name_of(path));
  CHECK(r.metadata.at("dataset") == dataset_name(expected));
  CHECK(r.metadata.at("units_original") == "m");
  return r;
}

struct Range {
  double min = 1e300, max = -1e300, sum = 0;
  int n = 0;
  void add(double v) {
    min = std::min(min, v);
    max = std::max(max, v);
    sum += v;
    ++n;
  }
  double span() const { return max - min; }
  double mean() const { return n ? sum / n : 0; }
};

// X mean and height span of one joint over the frames where it is tracked.
struct Track {
  Range x, y;
};
Track track(const Recording& r, int joint) {
  Track t;
  for (const UserFrame& f : r.frames) {
    if (f.state[static_cast<std::size_t>(joint)] != TrackingState::Tracked) continue;
    t.x.add(f.position_mm[static_cast<std::size_t>(joint)].x);
    t.y.add(f.position_mm[static_cast<std::size_t>(joint)].y);
  }
  return t;
}

// The right arm is the one that moves, and it is at the larger X.
void check_right_arm_action(const Recording& r, int hand_right, int hand_left, int shoulder_right,
                            int shoulder_left) {
  INFO(r.metadata.at("source"));
  Track hr = track(r, hand_right), hl = track(r, hand_left);
  REQUIRE(hr.y.n > 0);
  REQUIRE(hl.y.n > 0);
  CHECK(hr.y.span() > 2 * hl.y.span());
  CHECK(hr.x.mean() > hl.x.mean());
  CHECK(track(r, shoulder_right).x.mean() > track(r, shoulder_left).x.mean());
}

}  // namespace

TEST_CASE("MSR Action3D: every file, frames = lines / 20, labels from the name") {
  const std::set<std::string> included = {"01", "02", "05", "10", "11", "13", "14", "16"};
  int files = 0;
  for (const std::string& path : files_in("msr-action3d")) {
    if (name_of(path).find("_skeleton3D.txt") == std::string::npos) {
      CHECK_THROWS_AS(import_dataset(path), FormatError);  // the list of sequence names
      continue;
    }
    ++files;
    Recording r = load(path, Dataset::MsrAction3D);
    std::size_t lines = content_lines(path).size();
    CHECK(lines % 20 == 0);
    CHECK(r.frames.size() == lines / 20);
    CHECK(r.frames.size() >= 15);
    CHECK(r.frames.size() <= 76);
    CHECK(r.joints.name == "kinect-v1");
    CHECK(r.frames.back().time_s == Approx((r.frames.size() - 1) / 15.0));
    std::string n = name_of(path);
    CHECK(included.count(n.substr(1, 2)) == 1);
    CHECK(r.metadata.at("action_id") == std::to_string(std::stoi(n.substr(1, 2))));
    CHECK(r.metadata.at("subject") == std::to_string(std::stoi(n.substr(5, 2))));
    CHECK(r.metadata.at("repetition") == std::to_string(std::stoi(n.substr(9, 2))));
    REQUIRE(r.segments.size() == 1);
    CHECK(r.segments[0].label == r.metadata.at("class"));
    CHECK(r.segments[0].last_frame == r.frames.size() - 1);
    if (n == "a01_s02_e02_skeleton3D.txt") {
      // Upstream defect: the tracker swapped the sides in this take (the waving hand comes
      // as HandLeft, near x = 0, and HandRight sits at x = -0.7 m with confidence 0 in every
      // frame). The importer keeps the data as it is; this pins the defect down.
      CHECK(track(r, kv1::HandRight).y.n == 0);
      CHECK(track(r, kv1::ShoulderRight).x.mean() < track(r, kv1::ShoulderLeft).x.mean());
    } else if (n.rfind("a01_", 0) == 0) {
      CHECK(r.metadata.at("class") == "high arm wave");
      check_right_arm_action(r, kv1::HandRight, kv1::HandLeft, kv1::ShoulderRight,
                             kv1::ShoulderLeft);
    }
    if (n.rfind("a16_", 0) == 0) CHECK(r.metadata.at("class") == "jogging");
    // The tracker reports HipCenter, Spine and ShoulderCenter mostly with confidence 0.
    std::size_t inferred = 0;
    for (const UserFrame& f : r.frames) inferred += f.state[kv1::Spine] != TrackingState::Tracked;
    CHECK(inferred * 2 > r.frames.size());
  }
  CHECK(files == 48);  // SOURCES.md says 80; the folder holds s01-s03 only (3 x 8 x 2)
}

TEST_CASE("UTKinect: every sequence, duplicates dropped, segments from actionLabel.txt") {
  int files = 0;
  for (const std::string& path : files_in("utkinect")) {
    if (name_of(path).rfind("joints_", 0) != 0) continue;  // actionLabel.txt
    ++files;
    Recording r = load(path, Dataset::UTKinect);
    std::vector<std::string> rows = content_lines(path);
    CHECK(rows.size() >= 534);
    CHECK(rows.size() <= 603);
    std::vector<long long> numbers;
    for (const std::string& row : rows) {
      long long n = std::stoll(row);
      if (numbers.empty() || numbers.back() != n) numbers.push_back(n);
    }
    CHECK(r.frames.size() == numbers.size());
    std::size_t dropped = rows.size() - numbers.size();
    CHECK(dropped >= 8);
    CHECK(dropped <= 15);
    CHECK(r.metadata.at("duplicates_dropped") == std::to_string(dropped));
    CHECK(r.frames.front().time_s == Approx(numbers.front() / 30.0));
    CHECK(r.joints.name == "kinect-v1");
    CHECK(r.metadata.at("labels") == "actionLabel.txt");
    // Ten actions, each with rows (none of these five sequences has a NaN entry).
    REQUIRE(r.segments.size() == 10);
    const std::set<std::string> classes = {"walk",  "sitDown", "standUp", "pickUp",    "carry",
                                           "throw", "push",    "pull",    "waveHands", "clapHands"};
    for (const Segment& s : r.segments) CHECK(classes.count(s.label) == 1);
    if (name_of(path) == "joints_s01_e01.txt") {
      // walk: 252 390 -> the first frame numbered >= 252 to the last <= 390.
      const Segment& walk = r.segments[0];
      CHECK(walk.label == "walk");
      CHECK(numbers[walk.first_frame] >= 252);
      CHECK(numbers[walk.first_frame - 1] < 252);
      CHECK(numbers[walk.last_frame] <= 390);
      CHECK(numbers[walk.last_frame + 1] > 390);
    }
  }
  CHECK(files == 5);
}

TEST_CASE("MSRC-12: 1027 and 943 rows, leading rows without a user kept") {
  const std::map<std::string, std::pair<std::size_t, std::string>> expected = {
      {"P1_1_1_p06.csv", {1027, "6"}}, {"P1_1_1_p22.csv", {943, "22"}}};
  int files = 0;
  for (const std::string& path : files_in("msrc12")) {
    ++files;
    Recording r = load(path, Dataset::Msrc12);
    const auto& [rows, person] = expected.at(name_of(path));
    CHECK(r.frames.size() == rows);
    CHECK(r.metadata.at("subject") == person);
    CHECK(r.metadata.at("class") == "Start system / lift outstretched arms");
    CHECK(r.metadata.at("action_id") == "1");
    int leading = std::stoi(r.metadata.at("frames_without_user"));
    CHECK(leading >= 20);
    CHECK(leading <= 26);
    for (TrackingState s : r.frames.front().state) CHECK(s == TrackingState::NotTracked);
    CHECK(r.frames.front().time_s == 0);
    // ~30 fps: the mean step is about 33 ms.
    double step = r.frames.back().time_s / static_cast<double>(r.frames.size() - 1);
    CHECK(step > 0.030);
    CHECK(step < 0.040);
    // Lifting outstretched arms: both hands rise, the right one at the larger X.
    Track hr = track(r, kv1::HandRight), hl = track(r, kv1::HandLeft);
    CHECK(hr.x.mean() > hl.x.mean());
    CHECK(hr.y.span() > 500);
    CHECK(hl.y.span() > 500);
  }
  CHECK(files == 2);
}

TEST_CASE("Labanotation: 154-213 frame gestures, the 371-frame sample, wave hand is right") {
  int files = 0;
  for (const std::string& path : files_in("kinect-v2-labanotation")) {
    ++files;
    Recording r = load(path, Dataset::KinectV2Labanotation);
    CHECK(r.joints.name == "kinect-v2");
    CHECK(r.frames.front().time_s == 0);
    std::string n = name_of(path);
    if (n == "KinectReader_joints.csv") {
      CHECK(r.frames.size() == 371);
      CHECK(r.frames.back().time_s == Approx(12.4).margin(0.1));
      continue;
    }
    CHECK(r.frames.size() >= 154);
    CHECK(r.frames.size() <= 213);
    CHECK(r.frames.back().time_s > 5.0);
    CHECK(r.frames.back().time_s < 7.5);
    CHECK(r.metadata.at("action_id") == std::to_string(std::stoi(n.substr(3, 2))));
    REQUIRE(r.segments.size() == 1);
    if (n == "Ges01_wavehand.csv") {
      CHECK(r.metadata.at("class") == "wave hand");
      check_right_arm_action(r, kv2::HandRight, kv2::HandLeft, kv2::ShoulderRight,
                             kv2::ShoulderLeft);
      CHECK(track(r, kv2::WristRight).x.mean() > 0);
      CHECK(track(r, kv2::HandTipRight).x.mean() > 0);
    }
  }
  CHECK(files == 7);
}

TEST_CASE("NTU RGB+D: 103 frames, one body, drink water") {
  Recording r = load(root() + "/ntu-rgbd/S001C001P001R001A001.skeleton", Dataset::NtuRgbd);
  CHECK(r.frames.size() == 103);
  CHECK(r.joints.name == "kinect-v2");
  CHECK(r.metadata.at("ntu_bodies") == "1");
  CHECK(r.metadata.at("class") == "drink water");
  CHECK(r.metadata.at("action_id") == "1");
  CHECK(r.metadata.at("subject") == "1");
  CHECK(r.metadata.at("repetition") == "1");
  CHECK(r.frames.back().time_s == Approx(102 / 30.0));
  for (const UserFrame& f : r.frames) CHECK(f.state[kv2::Head] != TrackingState::NotTracked);
  CHECK(track(r, kv2::ShoulderRight).x.mean() > track(r, kv2::ShoulderLeft).x.mean());
  DatasetOptions second;
  second.ntu_body = 1;
  CHECK_THROWS_AS(import_dataset(root() + "/ntu-rgbd/S001C001P001R001A001.skeleton", second),
                  FormatError);
  CHECK(files_in("ntu-rgbd").size() == 1);
}
