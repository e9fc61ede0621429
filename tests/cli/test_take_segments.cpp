// The rules by which keys 0-9 mark a take's segments (drivers/cli/take_segments.h), frame by
// frame where the command's own test (test_cli_kinect_record) can only send keys at a
// sensor's pace: a key ends the open segment on its frame, 0 leaves frames to no key, two
// keys on one frame keep the later, --label fills the gaps, and what the performer is told.
#include <catch2/catch.hpp>

#include <stdexcept>

#include "take_segments.h"

using puppet::drivers::cli::KeySegments;
using puppet::drivers::cli::parse_key_labels;
using puppet::formats::Segment;

namespace {

void check(const std::vector<Segment>& got, const std::vector<Segment>& want) {
  REQUIRE(got.size() == want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    INFO("segment " << i);
    CHECK(got[i].label == want[i].label);
    CHECK(got[i].first_frame == want[i].first_frame);
    CHECK(got[i].last_frame == want[i].last_frame);
  }
}

}  // namespace

TEST_CASE("keys: a key ends the open segment on its frame, 0 ends it without a new one") {
  KeySegments keys({"wave", "jump"});
  CHECK(keys.key('1', 5, 0.5) == "segment wave from 0.50 s");
  CHECK(keys.open_label() == "wave");
  CHECK(keys.key('2', 20, 2.0) == "segment jump from 2.00 s");
  CHECK(keys.key('0', 31, 3.1) == "segment jump ends at 3.10 s");
  CHECK(keys.open_label().empty());
  CHECK(keys.key('0', 33, 3.3) == "key 0 at 3.30 s: no segment to end");
  CHECK(keys.key('2', 40, 4.0) == "segment jump from 4.00 s");
  CHECK(keys.key('2', 45, 4.5) == "segment jump from 4.50 s");  // a second repetition
  // The open one runs to the take's last frame.
  check(keys.segments(50, ""),
        {{"wave", 5, 19}, {"jump", 20, 30}, {"jump", 40, 44}, {"jump", 45, 49}});
  // --label over the frames no key covers, before, between and after.
  check(keys.segments(50, "rest"), {{"rest", 0, 4},
                                    {"wave", 5, 19},
                                    {"jump", 20, 30},
                                    {"rest", 31, 39},
                                    {"jump", 40, 44},
                                    {"jump", 45, 49}});
}

TEST_CASE("keys: two on one frame keep the later; others are told and ignored") {
  KeySegments keys({"wave", "jump"});
  CHECK(keys.key('\n', 0, 0).empty());
  CHECK(keys.key('\r', 0, 0).empty());
  CHECK(keys.key('\x1b', 0, 0).empty());  // an escape sequence's first byte
  CHECK(keys.key('3', 0, 0) == "key 3 has no name (--keys names keys 1 to 2): ignored");
  CHECK(keys.key('q', 0, 0) == "key q ignored: 1 to 9 start a segment, 0 ends it");
  keys.key('1', 0, 0);
  keys.key('2', 0, 0);
  keys.key('1', 10, 1);
  keys.key('0', 10, 1);  // ends wave before it had a frame
  check(keys.segments(20, ""), {{"jump", 0, 9}});
  check(keys.segments(20, "rest"), {{"jump", 0, 9}, {"rest", 10, 19}});
}

TEST_CASE("keys: no keys, and --label alone, as the take was recorded before keys") {
  const KeySegments none({});
  CHECK(none.segments(30, "").empty());
  check(none.segments(30, "wave"), {{"wave", 0, 29}});
  CHECK(none.segments(0, "wave").empty());
}

TEST_CASE("--keys names: up to nine, none empty, each one a recording holds") {
  CHECK(parse_key_labels("wave") == std::vector<std::string>{"wave"});
  CHECK(parse_key_labels("wave,jump,arms up") ==
        std::vector<std::string>{"wave", "jump", "arms up"});
  CHECK(parse_key_labels("1,2,3,4,5,6,7,8,9").size() == 9);
  CHECK_THROWS_WITH(parse_key_labels(""), "--keys: give key 1's name, then key 2's, ...");
  CHECK_THROWS_WITH(parse_key_labels("1,2,3,4,5,6,7,8,9,10"),
                    "--keys: 10 names, but only keys 1 to 9 take one");
  CHECK_THROWS_WITH(parse_key_labels(",wave"), "--keys: key 1's name is empty");
  CHECK_THROWS_WITH(parse_key_labels("wave,"), "--keys: key 2's name is empty");
  CHECK_THROWS_WITH(parse_key_labels(std::string(65536, 'w')),
                    "--keys: key 1's name: a segment label is 65536 bytes long (at most 65535)");
  CHECK(parse_key_labels(std::string(65535, 'w')).size() == 1);
}
