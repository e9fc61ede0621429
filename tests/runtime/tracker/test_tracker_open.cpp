// Opening tracker files: a good one opens with the summary it should have; foreign, wrong-
// version and damaged ones are refused, and every kind of wrong record with the status and
// the message that says what and where. Truncations and random damage: test_tracker_damage.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>

#include "test_paths.h"
#include "tracker_fixtures.h"

using namespace puppet;
using namespace puppet::test::tracker;
using puppet::test::ModelBytes;

namespace {

puppet_tracker_info info_of(const ModelBytes& bytes, puppet_status* status = nullptr) {
  puppet_tracker_info info;
  const puppet_status s = puppet_tracker_check(bytes.data(), bytes.size(), &info);
  if (status) *status = s;
  return info;
}

// `contents` as a file whose header says format 1.`minor` (the version is outside the
// checksum), checked.
puppet_tracker_info info_as_minor(const TrackerContents& contents, std::uint8_t minor,
                                  puppet_status* status) {
  ModelBytes bytes = bytes_of(contents);
  bytes[10] = minor;
  return info_of(bytes, status);
}

// The message refusing the hand-built tracker with `damage` done to it, which must be a
// section's content.
std::string content_refusal(void (*damage)(TrackerContents&)) {
  TrackerContents contents = hand_tracker();
  damage(contents);
  puppet_status status;
  const puppet_tracker_info info = info_of(bytes_of(contents), &status);
  CHECK(status == PUPPET_ERROR_SECTION_CONTENT);
  return info.message;
}

}  // namespace

TEST_CASE("the hand-built tracker opens and its summary says what it holds") {
  const ModelBytes bytes = bytes_of(hand_tracker());
  puppet_status status;
  const puppet_tracker_info info = info_of(bytes, &status);
  INFO(info.message);
  REQUIRE(status == PUPPET_OK);
  CHECK(std::string(info.message) == "ok");
  CHECK(info.format_major == 1);
  CHECK(info.format_minor == 2);
  CHECK(info.runtime_major == 1);
  CHECK(info.runtime_minor == 2);
  CHECK(info.file_bytes == bytes.size());
  CHECK(info.trees == 1);
  CHECK(info.parts == 21);
  CHECK(info.max_tree_depth == 2);  // the longest path: the root and a leaf
  CHECK(info.sample_pixels == 1024);
  CHECK(info.nodes == 3);
  CHECK(info.leaves == 2);
  CHECK(info.votes == 3);
  std::size_t workspace = 0;
  REQUIRE(puppet_tracker_workspace_size(bytes.data(), bytes.size(), &workspace) == PUPPET_OK);
  CHECK(workspace == info.workspace_bytes);
}

TEST_CASE("with the default settings the workspace stays within 1 MB") {
  // The defaults: a 320 x 240 working image, 1024 samples, 512 votes per joint.
  const ModelBytes bytes = bytes_of(random_forest(3, 20, 5, 500, 1));
  puppet_status status;
  const puppet_tracker_info info = info_of(bytes, &status);
  INFO(info.message);
  REQUIRE(status == PUPPET_OK);
  CHECK(info.sample_pixels == 1024);
  CHECK(info.max_tree_depth == 20);
  std::printf("measured: workspace %u bytes with the default settings (file %u bytes)\n",
              info.workspace_bytes, info.file_bytes);
  CHECK(info.workspace_bytes <= 1000000u);
}

TEST_CASE("a tracker of another format version is refused, naming both versions") {
  ModelBytes bytes = bytes_of(hand_tracker());
  bytes[8] = 2;
  bytes[10] = 0;
  puppet_status status;
  puppet_tracker_info info = info_of(bytes, &status);
  CHECK(status == PUPPET_ERROR_VERSION);
  CHECK(std::string(info.message) ==
        "the tracker is format 2.0; this runtime reads format 1.0 to 1.2");
  CHECK(info.format_major == 2);
  bytes[8] = 1;
  bytes[10] = 3;
  info = info_of(bytes, &status);
  CHECK(status == PUPPET_ERROR_VERSION);
  CHECK(std::string(info.message) ==
        "the tracker is format 1.3; this runtime reads format 1.0 to 1.2");
}

TEST_CASE("a format 1.0 tracker opens, without joint flags") {
  // The header's version is outside the checksum: the same bytes said to be 1.0.
  TrackerContents c = hand_tracker();
  for (rtk::TrackerJoint& j : c.joints) j.flags = 0;
  puppet_status status;
  puppet_tracker_info info = info_as_minor(c, 0, &status);
  CHECK(status == PUPPET_OK);
  CHECK(info.format_minor == 0);
  // Legs and arms flagged, as the defaults have them.
  info = info_as_minor(hand_tracker(), 0, &status);
  CHECK(status == PUPPET_ERROR_SECTION_CONTENT);
  CHECK(std::string(info.message) ==
        "section 2 (joints): joint 5: joint flags are format 1.1, the file says 1.0");
}

TEST_CASE("a format 1.1 tracker opens with the legs' flag, not with the arms' reach") {
  TrackerContents c = hand_tracker();
  for (rtk::TrackerJoint& j : c.joints) j.flags &= ~rtk::kJointWithinReach;
  puppet_status status;
  puppet_tracker_info info = info_as_minor(c, 1, &status);
  CHECK(status == PUPPET_OK);
  CHECK(info.format_minor == 1);
  info = info_as_minor(hand_tracker(), 1, &status);
  CHECK(status == PUPPET_ERROR_SECTION_CONTENT);
  CHECK(std::string(info.message) ==
        "section 2 (joints): joint 5: the within-reach flag is format 1.2, the file says 1.1");
}

TEST_CASE("a puppet model is not a tracker, nor is a tracker a model") {
  const ModelBytes model = puppet::test::tiny_model();
  puppet_status status;
  const puppet_tracker_info info = info_of(model, &status);
  CHECK(status == PUPPET_ERROR_BAD_MAGIC);
  CHECK(std::string(info.message) ==
        "not a puppet tracker (the file does not start with PUPPETTK)");
  const ModelBytes tracker = bytes_of(hand_tracker());
  puppet_model_info model_info;
  CHECK(puppet_model_check(tracker.data(), tracker.size(), &model_info) == PUPPET_ERROR_BAD_MAGIC);
  CHECK(std::string(model_info.message) ==
        "not a puppet model (the file does not start with PUPPETMD)");
}

TEST_CASE("null, misaligned and the checksum") {
  CHECK(puppet_tracker_check(nullptr, 100, nullptr) == PUPPET_ERROR_NULL_ARGUMENT);
  const ModelBytes bytes = bytes_of(hand_tracker());
  ModelBytes shifted(bytes.size() + 4);
  std::memcpy(shifted.data() + 4, bytes.data(), bytes.size());
  CHECK(puppet_tracker_check(shifted.data() + 4, bytes.size(), nullptr) == PUPPET_ERROR_MISALIGNED);
  ModelBytes damaged = bytes;
  damaged[damaged.size() / 2] ^= 1;
  CHECK(puppet_tracker_check(damaged.data(), damaged.size(), nullptr) == PUPPET_ERROR_CHECKSUM);
}

TEST_CASE("every kind of wrong record is refused with what and where") {
  struct Case {
    const char* what;
    void (*damage)(TrackerContents&);
    const char* message;
  };
  const Case cases[] = {
      {"a sample cap of 0", [](TrackerContents& c) { c.settings.sample_pixels = 0; },
       "section 1 (settings): sample_pixels 0 outside 1 to 16384"},
      {"another width", [](TrackerContents& c) { c.settings.width = 640; },
       "section 1 (settings): width 640 outside 320 to 320"},
      {"a depth range upside down",
       [](TrackerContents& c) {
         c.settings.min_depth_mm = 3000;
         c.settings.max_depth_mm = 2000;
       },
       "section 1 (settings): the depths must grow: min_depth_mm 3000 < max_depth_mm 2000 < "
       "probe_far_mm 10000"},
      {"inferred above tracked",
       [](TrackerContents& c) { c.settings.inferred_q15 = c.settings.tracked_q15 + 1; },
       "section 1 (settings): inferred_q15 13108 above tracked_q15 13107"},
      {"a focal length of 50 px", [](TrackerContents& c) { c.settings.focal_q16 = 50 << 16; },
       "section 1 (settings): the intrinsics (focal_q16 3276800, centre 10485760, 7864320) are "
       "outside 100 to 2000 px and the image"},
      {"a reserved word", [](TrackerContents& c) { c.settings.reserved[1] = 1; },
       "section 1 (settings): a reserved word is not 0"},
      {"a parent off the Kinect tree", [](TrackerContents& c) { c.joints[5].parent = 3; },
       "section 2 (joints): joint 5: parent 3, the Kinect v1 tree has 4"},
      {"a mirror that is not an involution", [](TrackerContents& c) { c.joints[4].mirror = 9; },
       "section 2 (joints): joint 4: mirror 9 is not a joint whose mirror is 4"},
      {"a mirror that breaks the chains",
       [](TrackerContents& c) {
         c.joints[5].mirror = 5;  // the elbows stay themselves, the wrists still swap
         c.joints[9].mirror = 9;
       },
       "section 2 (joints): joint 5: mirror 5 does not hang from the mirror of its parent"},
      {"a bandwidth of 5 mm", [](TrackerContents& c) { c.joints[7].bandwidth_mm = 5; },
       "section 2 (joints): joint 7: bandwidth 5 mm outside 10 to 1000"},
      {"bone bounds crossed", [](TrackerContents& c) { c.joints[13].bone_min_mm = 600; },
       "section 2 (joints): joint 13: bone bounds 600 to 550 mm are not 1 <= min <= max <= 2000 "
       "(HipCenter: 0 and 0)"},
      {"a step limit of 0", [](TrackerContents& c) { c.joints[2].max_step_mm = 0; },
       "section 2 (joints): joint 2: max_step_mm 0, an unknown flag or a reserved field not 0"},
      {"an unknown joint flag", [](TrackerContents& c) { c.joints[3].flags = 4; },
       "section 2 (joints): joint 3: max_step_mm 0, an unknown flag or a reserved field not 0"},
      {"no trees", [](TrackerContents& c) { c.trees.clear(); },
       "the tracker needs section 3 (trees) with 1 to 8 records"},
      {"a tree's nodes not where the last one's end",
       [](TrackerContents& c) { c.trees[0].first_node = 1; },
       "section 3 (trees): tree 0: nodes from 1 and leaves from 0, expected 0 and 0, at least "
       "one of each"},
      {"a next at its own left child", [](TrackerContents& c) { c.nodes[0].next = 1; },
       "section 4 (nodes): tree 0 node 0: next is not inside its subtree after the left child"},
      {"a next past the tree", [](TrackerContents& c) { c.nodes[0].next = 3; },
       "section 4 (nodes): tree 0 node 0: next is not inside its subtree after the left child"},
      {"a leaf index past the leaves", [](TrackerContents& c) { c.nodes[2].next = 2; },
       "section 4 (nodes): tree 0 node 2: leaf index past the tree's leaves"},
      {"a probe beyond 4000 mm", [](TrackerContents& c) { c.nodes[0].u[1] = -4001; },
       "section 4 (nodes): tree 0 node 0: a probe offset beyond 4000 mm"},
      {"an unknown node flag", [](TrackerContents& c) { c.nodes[1].flags |= 2; },
       "section 4 (nodes): tree 0 node 1: unknown flags"},
      {"a leaf with probes", [](TrackerContents& c) { c.nodes[1].threshold_mm = 4; },
       "section 4 (nodes): tree 0 node 1: a leaf's probes are not 0"},
      {"a leaf in a split's place", [](TrackerContents& c) { c.nodes[0] = c.nodes[1]; },
       "section 4 (nodes): tree 0 node 0: a leaf where the preorder needs a split"},
      {"a leaf's votes not after the last leaf's",
       [](TrackerContents& c) { c.leaves[1].first_vote = 2; },
       "section 5 (leaves): leaf 1: its votes do not follow the previous leaf's"},
      {"a part past the parts", [](TrackerContents& c) { c.leaves[0].part = 21; },
       "section 5 (leaves): leaf 0: part past the parts, share 0 or a reserved byte not 0"},
      {"votes out of joint order", [](TrackerContents& c) { std::swap(c.votes[1], c.votes[2]); },
       "section 5 (leaves): leaf 1: vote joints are not increasing joints below 20"},
      {"a vote of weight 0", [](TrackerContents& c) { c.votes[0].weight_q8 = 0; },
       "section 5 (leaves): leaf 0: a vote of weight 0"},
      {"a vote offset beyond 4 m", [](TrackerContents& c) { c.votes[2].offset_mm[2] = 4001; },
       "section 5 (leaves): leaf 1: a vote offset beyond 4000 mm"},
      {"more votes than the leaves cast", [](TrackerContents& c) { c.votes.push_back(c.votes[0]); },
       "the tracker needs section 6 (votes) with 3 records, it has 4"},
      {"a depth table that is not monotonic", [](TrackerContents& c) { c.depth_table[600] = 900; },
       "section 7 (depth table): raw 601 maps to 673 mm, nearer than a smaller raw value's 900"},
      {"no reading at raw 2047 that reads", [](TrackerContents& c) { c.depth_table[2047] = 5; },
       "section 7 (depth table): raw 2047 (no reading) must map to 0"},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    CHECK(content_refusal(c.damage) == c.message);
  }
}

TEST_CASE("sides by chain only on a pair that can take it") {
  struct Case {
    const char* what;
    void (*damage)(TrackerContents&);
    int joint;
  };
  const Case cases[] = {
      {"one leg only", [](TrackerContents& c) { c.joints[18].flags = 0; }, 14},
      {"the hips (their parent is the midline)",
       [](TrackerContents& c) { c.joints[12].flags = c.joints[16].flags = 1; }, 12},
      {"the head (the midline)", [](TrackerContents& c) { c.joints[3].flags = 1; }, 3},
      {"two bandwidths", [](TrackerContents& c) { c.joints[17].bandwidth_mm = 70; }, 13},
  };
  for (const Case& c : cases) {
    INFO(c.what);
    CHECK(content_refusal(c.damage) == "section 2 (joints): joint " + std::to_string(c.joint) +
                                           ": sides by chain needs a mirror with the flag and "
                                           "the same bandwidth, and a parent off the midline");
  }
}

TEST_CASE("within reach only on a joint with a parent and without sides by chain") {
  CHECK(content_refusal([](TrackerContents& c) { c.joints[0].flags = rtk::kJointWithinReach; }) ==
        "section 2 (joints): joint 0: the within-reach flag needs a parent and no sides by "
        "chain");
  CHECK(content_refusal([](TrackerContents& c) {
          c.joints[13].flags |= rtk::kJointWithinReach;
          c.joints[17].flags |= rtk::kJointWithinReach;
        }) ==
        "section 2 (joints): joint 13: the within-reach flag needs a parent and no sides "
        "by chain");
  // The head (a midline joint with a parent) may take it.
  TrackerContents head = hand_tracker();
  head.joints[3].flags = rtk::kJointWithinReach;
  puppet_status status;
  info_of(bytes_of(head), &status);
  CHECK(status == PUPPET_OK);
}

TEST_CASE("a tree deeper than max_tree_depth is refused, one as deep opens") {
  TrackerContents c = hand_tracker();
  for (int depth : {2, 7, 20, 32}) {
    comb_tree(depth, &c);
    c.settings.max_tree_depth = static_cast<std::uint16_t>(depth);
    puppet_status status;
    puppet_tracker_info info = info_of(bytes_of(c), &status);
    INFO("depth " << depth << ": " << info.message);
    CHECK(status == PUPPET_OK);
    CHECK(info.max_tree_depth == depth);
    c.settings.max_tree_depth = static_cast<std::uint16_t>(depth - 1);
    info = info_of(bytes_of(c), &status);
    CHECK(status == PUPPET_ERROR_SECTION_CONTENT);
    CHECK(std::string(info.message).find("a path longer than max_tree_depth") != std::string::npos);
  }
  // 33 nodes on a path: past what any file may say (kMaxTreeDepth).
  comb_tree(33, &c);
  c.settings.max_tree_depth = 32;
  puppet_status status;
  const puppet_tracker_info info = info_of(bytes_of(c), &status);
  CHECK(status == PUPPET_ERROR_SECTION_CONTENT);
  CHECK(std::string(info.message) ==
        "section 4 (nodes): tree 0 node 32: a path longer than max_tree_depth 32");
}

TEST_CASE("the writer refuses to write a tracker the runtime refuses") {
  TrackerContents c = hand_tracker();
  c.nodes[0].next = 1;
  const std::string path = puppet::test::scratch_dir("tracker_writer") + "/bad.tracker";
  CHECK_THROWS_WITH(trainer::tracker::write_tracker_file(path, c),
                    Catch::Contains("the runtime refuses the tracker: section 4 (nodes)"));
  c = hand_tracker();
  trainer::tracker::write_tracker_file(path, c);
  const ModelBytes written = bytes_of(c);
  std::FILE* f = std::fopen(path.c_str(), "rb");
  REQUIRE(f);
  std::vector<std::uint8_t> read(written.size() + 1);
  const std::size_t n = std::fread(read.data(), 1, read.size(), f);
  std::fclose(f);
  REQUIRE(n == written.size());
  CHECK(std::memcmp(read.data(), written.data(), n) == 0);
}
