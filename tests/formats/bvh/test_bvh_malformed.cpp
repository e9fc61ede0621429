// Every kind of bad input ends in a FormatError naming the file and the right line.
#include <catch2/catch.hpp>

#include "bvh/bvh.h"
#include "bvh_test_support.h"

using namespace puppet::formats;
using Catch::Matchers::Contains;
using puppet::test::bvh_fixture_text;
using puppet::test::replaced;

namespace {

const std::string& chain() {
  static const std::string text = bvh_fixture_text("chain_unusual_order.bvh");
  return text;
}

void require_error(const std::string& text, std::size_t line, const std::string& fragment) {
  try {
    parse_bvh(text, "bad.bvh");
    FAIL("parsed without error; expected: " << fragment);
  } catch (const FormatError& e) {
    INFO(e.what());
    CHECK(e.where().file == "bad.bvh");
    CHECK(e.where().line == line);
    CHECK_THAT(e.what(), Contains(fragment));
    CHECK_THAT(e.what(), Contains("bad.bvh:" + std::to_string(line) + ":"));
  }
}

// A chain of `depth` nested joints, each with one channel, and one frame of zeros.
std::string nested(std::size_t depth) {
  std::string text = "HIERARCHY\nROOT j0\n{\nOFFSET 0 0 0\nCHANNELS 1 Zrotation\n";
  for (std::size_t i = 1; i < depth; ++i) {
    text += "JOINT j" + std::to_string(i) + "\n{\nOFFSET 0 1 0\nCHANNELS 1 Zrotation\n";
  }
  for (std::size_t i = 0; i < depth; ++i) text += "}\n";
  text += "MOTION\nFrames: 1\nFrame Time: 0.1\n";
  for (std::size_t i = 0; i < depth; ++i) text += "0 ";
  return text + "\n";
}

// A root with `children` joints under it, no channels.
std::string wide(std::size_t children) {
  std::string text = "HIERARCHY\nROOT r\n{\nOFFSET 0 0 0\n";
  for (std::size_t i = 0; i < children; ++i) {
    text += "JOINT c" + std::to_string(i) + " { OFFSET 1 0 0 }\n";
  }
  return text + "}\nMOTION\nFrames: 0\nFrame Time: 0.1\n";
}

}  // namespace

TEST_CASE("bvh malformed: the fixture itself is fine") {
  REQUIRE_NOTHROW(parse_bvh(chain(), "ok.bvh"));
}

TEST_CASE("bvh malformed: empty, or not a BVH file at all") {
  require_error("", 1, "expected 'HIERARCHY', found end of file");
  require_error("\n\n  \n", 1, "expected 'HIERARCHY'");
  require_error("PK\x03\x04 binary", 1, "expected 'HIERARCHY', found 'PK");
  require_error("HIERARCHY\nMOTION\n", 2, "expected ROOT, found 'MOTION'");
}

TEST_CASE("bvh malformed: truncated anywhere before the last value") {
  const std::string& text = chain();
  const std::size_t last_value = text.rfind("15.125");
  for (std::size_t cut = 0; cut < last_value; ++cut) {
    INFO("cut at byte " << cut);
    CHECK_THROWS_AS(parse_bvh(text.substr(0, cut), "cut.bvh"), FormatError);
  }
  require_error(text.substr(0, text.find("End Site") + 3), 14,
                "expected 'Site', found end of file");
  require_error(text.substr(0, text.find("\nMOTION")), 20, "expected 'MOTION', found end of file");
  require_error(text.substr(0, text.rfind("\n-12.5")), 25, "the file ends before frame 3 of 3");
}

TEST_CASE("bvh malformed: channel counts and names") {
  // Fewer names than the count says: the next name is a keyword.
  require_error(replaced(chain(), "CHANNELS 3 Xrotation", "CHANNELS 4 Xrotation"), 10,
                "unknown channel 'JOINT'");
  // More names than the count: the extra one is where JOINT/End Site/} should be.
  require_error(replaced(chain(), "CHANNELS 3 Xrotation", "CHANNELS 2 Xrotation"), 9,
                "expected JOINT, End Site or '}', found 'Zrotation'");
  require_error(replaced(chain(), "CHANNELS 3", "CHANNELS 7"), 9, "out of range [0, 6]");
  require_error(replaced(chain(), "CHANNELS 3", "CHANNELS -1"), 9, "out of range");
  require_error(replaced(chain(), "CHANNELS 3", "CHANNELS 2.5"), 9, "expected an integer");
  require_error(replaced(chain(), "CHANNELS 3 Xrotation", "CHANNELS 3 Wrotation"), 9,
                "unknown channel 'Wrotation'");
  require_error(replaced(chain(), "Xrotation Yrotation Zrotation", "Xrotation Xrotation Zrotation"),
                9, "channel Xrotation given twice");
}

TEST_CASE("bvh malformed: frame counts and rows") {
  require_error(replaced(chain(), "Frames:\t3", "Frames:\t4"), 26,
                "the file ends before frame 4 of 4");
  require_error(replaced(chain(), "Frames:\t3", "Frames:\t2"), 26,
                "more data after the 2 declared frames");
  require_error(replaced(chain(), "Frames:\t3", "Frames:\t-3"), 22, "out of range");
  require_error(replaced(chain(), "Frames:\t3", "Frames:\t1000000000"), 22, "out of range");
  require_error(replaced(chain(), "Frames:\t3", "Frames:\tthree"), 22, "expected an integer");
  require_error(replaced(chain(), "Frames:", "Frame:"), 22, "expected 'Frames:', found 'Frame:'");
  require_error(replaced(chain(), "0 0 90 90\n", "0 0 90\n"), 25,
                "frame 2 of 3 has 10 values, expected 11");
  require_error(replaced(chain(), "0 0 90 90\n", "0 0 90 90 1\n"), 25,
                "frame 2 of 3 has more than");
  // A row broken over two lines is one short row and one stray line.
  require_error(replaced(chain(), "0 0 90 90\n", "0 0\n90 90\n"), 25, "has 9 values, expected 11");
  require_error(replaced(chain(), "0 0 90 90\n", "0 0 90 9O\n"), 25,
                "expected a number for a channel value, found '9O'");
}

TEST_CASE("bvh malformed: NaN, infinities and huge numbers") {
  for (const char* bad : {"nan", "NaN", "inf", "-inf", "infinity", "1e300", "1e10", "-2e9"}) {
    INFO(bad);
    require_error(replaced(chain(), "0 0 90 90\n", std::string("0 0 90 ") + bad + "\n"), 25,
                  "channel value");
    require_error(replaced(chain(), "OFFSET 10   0 0", std::string("OFFSET 10 ") + bad + " 0"), 12,
                  "OFFSET");
  }
  require_error(replaced(chain(), "OFFSET 10   0 0", "OFFSET 10 0"), 13,
                "expected a number for OFFSET, found 'CHANNELS'");
  require_error(replaced(chain(), "0.04", "1.5abc"), 23, "found '1.5abc'");
}

TEST_CASE("bvh malformed: frame time zero, negative, absurd or missing") {
  for (const char* bad : {"0", "-0.04", "1e-9", "4000"}) {
    INFO(bad);
    require_error(replaced(chain(), "0.04", bad), 23, "outside [1e-6, 3600] s");
  }
  require_error(replaced(chain(), "0.04", "nan"), 23, "Frame Time");
  require_error(replaced(chain(), "Frame Time:", "FrameTime:"), 23,
                "expected 'Frame', found 'FrameTime:'");
  require_error(replaced(chain(), "Frame Time:\t0.04\n", ""), 23, "expected 'Frame', found '0'");
}

TEST_CASE("bvh malformed: missing or extra braces") {
  require_error(replaced(chain(), "JOINT Mid\n\t{", "JOINT Mid\n"), 8,
                "expected '{', found 'OFFSET'");
  require_error(replaced(chain(), "\t}\n}\nMOTION", "\t}\nMOTION"), 20,
                "expected JOINT, End Site or '}', found 'MOTION'");
  require_error(replaced(chain(), "}\nMOTION", "}\n}\nMOTION"), 21, "expected 'MOTION', found '}'");
  // An End Site left open takes the next '}', so the root is the block left unclosed.
  require_error(replaced(chain(), "\t\t\t\tOFFSET 0 0 5\n\t\t\t}", "\t\t\t\tOFFSET 0 0 5"), 20,
                "expected JOINT, End Site or '}', found 'MOTION'");
}

TEST_CASE("bvh malformed: bad blocks") {
  require_error(replaced(chain(), "JOINT Mid", "JOINT Pelvis"), 6, "duplicate joint name 'Pelvis'");
  require_error(replaced(chain(), "JOINT Mid", "JOINT"), 7, "expected a joint name, found '{'");
  require_error(replaced(chain(), "JOINT Mid", "ROOT Mid"), 6,
                "expected JOINT, End Site or '}', found 'ROOT'");
  require_error(replaced(chain(), "End Site", "End Sight"), 14, "expected 'Site', found 'Sight'");
  require_error(replaced(chain(), "OFFSET 0 0 5", "OFFSET 0 0 5\nCHANNELS 1 Xrotation"), 17,
                "expected '}' closing the End Site, found 'CHANNELS'");
  require_error(replaced(chain(), "OFFSET 0 0 5", "OFFSET 0 0 5\nJOINT Tail"), 17,
                "expected '}' closing the End Site, found 'JOINT'");
  require_error(replaced(chain(), "OFFSET 0 10 0", "CHANNELS 1 Zrotation"), 8,
                "expected 'OFFSET', found 'CHANNELS'");
  require_error(replaced(chain(), "MOTION", "MOTOIN"), 21, "expected 'MOTION', found 'MOTOIN'");
}

TEST_CASE("bvh malformed: depth and joint count are bounded, without recursion") {
  const BvhFile deep = parse_bvh(nested(kBvhMaxDepth), "deep.bvh");
  CHECK(deep.skeleton.size() == kBvhMaxDepth);
  CHECK(deep.skeleton.depth(static_cast<int>(kBvhMaxDepth) - 1) ==
        static_cast<int>(kBvhMaxDepth) - 1);
  require_error(nested(kBvhMaxDepth + 1), 4 * kBvhMaxDepth + 2, "nested deeper than 1024 levels");
  require_error(nested(100000), 4 * kBvhMaxDepth + 2, "nested deeper than 1024 levels");
  CHECK(parse_bvh(wide(kBvhMaxJoints - 1), "wide.bvh").skeleton.size() == kBvhMaxJoints);
  require_error(wide(kBvhMaxJoints), 4 + kBvhMaxJoints, "more than 10000 joints");
}
