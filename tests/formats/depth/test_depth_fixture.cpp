// The MSR depth importer on MAT v5 files built here: exact values and layout (column-major
// in, frame-major row-major out), compressed and plain variables, both byte orders, the
// small element form, other storage types, which variable is chosen, labels from the name.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>

#include "core/error.h"
#include "depth/depth_maps.h"
#include "mat_fixture.h"
#include "test_paths.h"

using namespace puppet::formats;
namespace mat = puppet::test::mat;

namespace {

const std::string kName = "a05_s02_e01_sdepth.mat";

void check_fixture(const DepthSequence& d) {
  REQUIRE(d.width == mat::kCols);
  REQUIRE(d.height == mat::kRows);
  REQUIRE(d.frame_count() == mat::kFrames);
  REQUIRE(d.values.size() == mat::kRows * mat::kCols * mat::kFrames);
  for (std::uint32_t f = 0; f < mat::kFrames; ++f)
    for (std::uint32_t r = 0; r < mat::kRows; ++r)
      for (std::uint32_t c = 0; c < mat::kCols; ++c) {
        INFO("r " << r << " c " << c << " f " << f);
        REQUIRE(d.values[f * d.width * d.height + r * d.width + c] == mat::fixture_value(r, c, f));
      }
}

std::string with(const mat::Encoder& e, const std::string& elements) {
  return e.header() + elements;
}

}  // namespace

TEST_CASE("compressed uint16 depth array: exact values, layout and labels") {
  const DepthSequence d = parse_msr_depth_mat(mat::fixture_file(true), "data/" + kName);
  check_fixture(d);
  // Spot checks written out: row 0 is the first row, frame 1 starts after a whole frame.
  CHECK(d.values[0] == 1);     // r0 c0 f0
  CHECK(d.values[1] == 2);     // r0 c1 f0
  CHECK(d.values[4] == 11);    // r1 c0 f0
  CHECK(d.values[12] == 101);  // r0 c0 f1
  CHECK(d.values[23] == 124);  // r2 c3 f1
  CHECK(d.fps == 15);
  CHECK(d.metadata.at("source") == kName);
  CHECK(d.metadata.at("dataset") == "MSR Action3D");
  CHECK(d.metadata.at("class") == "forward punch");
  CHECK(d.metadata.at("action_id") == "5");
  CHECK(d.metadata.at("subject") == "2");
  CHECK(d.metadata.at("repetition") == "1");
  CHECK(d.metadata.at("variable") == "depth");
  CHECK(d.metadata.at("units") == "MSR depth counts (about 5 mm each, see SOURCES.md)");
}

TEST_CASE("plain miMATRIX and big-endian files read the same") {
  check_fixture(parse_msr_depth_mat(mat::fixture_file(false), kName));
  check_fixture(parse_msr_depth_mat(mat::fixture_file(true, true), kName));
  check_fixture(parse_msr_depth_mat(mat::fixture_file(false, true), kName));
}

TEST_CASE("the dataset's action names") {
  const std::pair<const char*, const char*> actions[] = {
      {"a01", "high arm wave"}, {"a02", "horizontal arm wave"},
      {"a05", "forward punch"}, {"a10", "hand clap"},
      {"a11", "two hand wave"}, {"a13", "bend"},
      {"a14", "forward kick"},  {"a16", "jogging"}};
  for (const auto& [id, name] : actions) {
    const auto d =
        parse_msr_depth_mat(mat::fixture_file(true), std::string(id) + "_s03_e02_sdepth.mat");
    CHECK(d.metadata.at("class") == name);
    CHECK(d.metadata.at("subject") == "3");
    CHECK(d.metadata.at("repetition") == "2");
  }
  const auto other = parse_msr_depth_mat(mat::fixture_file(true), "mine.mat");
  CHECK(other.metadata.count("class") == 0);
  CHECK(other.metadata.at("labels").find("none") == 0);
}

TEST_CASE("small element form, 2-D arrays and other storage types") {
  const mat::Encoder e;
  SECTION("a 1x2 uint8-stored array named in the small form is one frame") {
    // Name "img" (3 bytes) and the 2-byte real part both use the 4-byte small form.
    const std::string m =
        e.matrix("img", mat::mxDOUBLE, {1, 2}, e.element(mat::miUINT8, std::string("\x07\xFF")));
    const DepthSequence d = parse_msr_depth_mat(with(e, e.compressed(m)), "x.mat");
    REQUIRE(d.width == 2);
    REQUIRE(d.height == 1);
    REQUIRE(d.frame_count() == 1);
    CHECK(d.values == std::vector<std::uint16_t>{7, 255});
    CHECK(d.metadata.at("variable") == "img");
  }
  SECTION("double storage, 2 rows x 2 cols") {
    const std::string real =
        e.element(mat::miDOUBLE, e.f64(0) + e.f64(65535) + e.f64(3) + e.f64(4));  // column-major
    const DepthSequence d =
        parse_msr_depth_mat(with(e, e.matrix("depth", mat::mxDOUBLE, {2, 2}, real)), "x.mat");
    CHECK(d.values == std::vector<std::uint16_t>{0, 3, 65535, 4});
  }
  SECTION("int16 storage") {
    const mat::Encoder be(true);
    const std::string real = be.element(mat::miINT16, be.u16(500) + be.u16(9) + be.u16(0));
    const DepthSequence d =
        parse_msr_depth_mat(with(be, be.compressed(be.matrix("z", 10, {3, 1}, real))), "x.mat");
    CHECK(d.values == std::vector<std::uint16_t>{500, 9, 0});
  }
}

TEST_CASE("values that are not counts are refused with their offset") {
  const mat::Encoder e;
  auto refuse = [&](const std::string& real, const char* text) {
    const std::string file = with(e, e.matrix("depth", mat::mxDOUBLE, {1, 2}, real));
    try {
      parse_msr_depth_mat(file, "x.mat");
      FAIL("accepted");
    } catch (const FormatError& err) {
      CHECK_THAT(err.what(), Catch::Contains(text));
      // The bad value is the second and last double of the file.
      CHECK(err.where().has_byte);
      CHECK(err.where().byte == file.size() - 8);
    }
  };
  refuse(e.element(mat::miDOUBLE, e.f64(1) + e.f64(1.5)), "value 1.5");
  refuse(e.element(mat::miDOUBLE, e.f64(1) + e.f64(std::nan(""))), "not a count");
  refuse(e.element(mat::miDOUBLE, e.f64(1) + e.f64(65536)), "65536");
  // int16 -3: the small form holds both values in the tag's second word.
  CHECK_THROWS_WITH(
      parse_msr_depth_mat(with(e, e.matrix("depth", mat::mxDOUBLE, {1, 2},
                                           e.element(mat::miINT16, e.u16(4) + e.u16(0xFFFD)))),
                          "x.mat"),
      Catch::Contains("value -3 (element 1)"));
}

TEST_CASE("which variable is the depth array") {
  const mat::Encoder e;
  const std::string text = e.matrix("note", mat::mxCHAR, {1, 2}, e.element(16, "hi"));
  const std::string img = e.uint16_matrix("img", mat::mxUINT16, {1, 1}, {42});
  const std::string cube = e.uint16_matrix("cube", mat::mxUINT16, {1, 1, 1}, {43});
  const std::string depth = e.uint16_matrix("depth", mat::mxUINT16, {1, 1, 1}, {44});
  const std::string unnamed = e.uint16_matrix("", mat::mxUINT16, {1, 1}, {45});
  const std::string four_d = e.uint16_matrix("vol", mat::mxUINT16, {1, 1, 1, 1}, {46});
  auto first = [&](const std::string& elements) {
    return parse_msr_depth_mat(with(e, elements), "x.mat").values.at(0);
  };
  CHECK(first(text + img + cube + depth) == 44);  // `depth` wins
  CHECK(first(e.compressed(text) + img + e.compressed(depth)) == 44);
  CHECK(first(text + unnamed + four_d + img + cube) == 42);  // first named 2-D/3-D
  CHECK(first(cube + img) == 43);
  CHECK_THROWS_WITH(parse_msr_depth_mat(with(e, text + unnamed + four_d), "x.mat"),
                    Catch::Contains("no 2-D or 3-D real numeric array") &&
                        Catch::Contains("'note' (char 1x2)") &&
                        Catch::Contains("'vol' (uint16 1x1x1x1)"));
}

TEST_CASE("looks_like_mat_v5") {
  const std::string f = mat::fixture_file(true);
  CHECK(looks_like_mat_v5(f));
  CHECK(looks_like_mat_v5(mat::fixture_file(true, true)));
  CHECK(looks_like_mat_v5(f.substr(0, 128)));
  CHECK_FALSE(looks_like_mat_v5(f.substr(0, 127)));
  std::string bad = f;
  bad[126] = 'X';
  CHECK_FALSE(looks_like_mat_v5(bad));
  bad = f;
  bad[125] = 2;  // version 0x0200
  CHECK_FALSE(looks_like_mat_v5(bad));
  CHECK_FALSE(looks_like_mat_v5(mat::Encoder().header("MATLAB 7.3 MAT-file")));
  CHECK_FALSE(looks_like_mat_v5(std::string(200, ' ')));
}

TEST_CASE("read_msr_depth_mat reads a file; a missing file is a FormatError") {
  const std::string path = puppet::test::scratch_dir("depth_read") + "/" + kName;
  {
    std::ofstream out(path, std::ios::binary);
    out << mat::fixture_file(true);
  }
  check_fixture(read_msr_depth_mat(path));
  CHECK_THROWS_AS(read_msr_depth_mat(path + ".missing"), FormatError);
}
