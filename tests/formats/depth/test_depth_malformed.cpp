// Malformed MAT v5 files: each must end in a FormatError that names the byte offset (inside
// a compressed element: its file offset and the inflated offset) and says what is wrong.
#include <catch2/catch.hpp>

#include "core/error.h"
#include "depth/depth_maps.h"
#include "mat_fixture.h"

using namespace puppet::formats;
namespace mat = puppet::test::mat;

namespace {

FormatError error_of(const std::string& bytes) {
  try {
    parse_msr_depth_mat(bytes, "bad.mat");
  } catch (const FormatError& e) {
    return e;
  }
  FAIL("accepted a malformed file");
  return FormatError(Location::whole(""), "");
}

void refused(const std::string& bytes, const std::string& text, std::size_t byte) {
  const FormatError e = error_of(bytes);
  INFO(e.what());
  CHECK_THAT(e.what(), Catch::Contains(text));
  CHECK(e.where().file == "bad.mat");
  CHECK(e.where().has_byte);
  CHECK(e.where().byte == byte);
}

// Patches a 32-bit little-endian value at `at`.
std::string patched(std::string s, std::size_t at, std::uint32_t v) {
  const std::string b = mat::Encoder().u32(v);
  s.replace(at, 4, b);
  return s;
}

const mat::Encoder e;

}  // namespace

TEST_CASE("a file cut at any byte is refused") {
  for (bool compressed : {true, false})
    for (bool big : {false, true}) {
      const std::string f = mat::fixture_file(compressed, big);
      for (std::size_t n = 0; n < f.size(); ++n) {
        INFO("compressed " << compressed << " big " << big << " cut at " << n);
        CHECK_THROWS_AS(parse_msr_depth_mat(f.substr(0, n), "bad.mat"), FormatError);
      }
    }
}

TEST_CASE("the header") {
  const std::string f = mat::fixture_file(true);
  refused(f.substr(0, 100), "fewer than the 128-byte MAT-file header", 0);
  refused(e.header("MATLAB 7.3 MAT-file, HDF5") + f.substr(128), "v7.3", 0);
  refused(e.header("MATLAB 4.0") + f.substr(128), "does not start with 'MATLAB 5.0 MAT-file'", 0);
  std::string bad = f;
  bad[126] = 'X';
  bad[127] = 'Y';
  refused(bad, "endianness indicator is 0x58 0x59", 126);
  bad = f;
  bad[125] = 2;
  refused(bad, "version 512", 124);
  // 'MI' on a little-endian file: the tags read big-endian are nonsense.
  bad = f;
  bad[126] = 'M';
  bad[127] = 'I';
  CHECK_THROWS_AS(parse_msr_depth_mat(bad, "bad.mat"), FormatError);
  refused(e.header(), "holds no variables", 128);
}

TEST_CASE("top-level elements") {
  const std::string m = mat::fixture_matrix();
  refused(e.header() + m + "abc", "3 stray bytes", 128 + m.size());
  refused(e.header() + e.element(mat::miDOUBLE, e.f64(1)), "is not a variable", 128);
  refused(e.header() + patched(m, 4, 4096), "declares 4096 bytes but only", 128);
  // The size fits what remains, its padding to 8 does not.
  refused(e.header() + patched(m, 4, static_cast<std::uint32_t>(m.size() - 8 + 3)) + "xyz",
          "padding", 128);
}

TEST_CASE("compressed elements: lying sizes, zip bombs, corrupt streams") {
  const std::string m = mat::fixture_matrix();
  const std::size_t inner_size = m.size() - 8;
  SECTION("the inner matrix declares more than the stream inflates to") {
    refused(e.header() + e.compressed(patched(m, 4, static_cast<std::uint32_t>(inner_size + 64))),
            "in the compressed element at byte 128, inflated offset 0: element of type miMATRIX "
            "declares",
            128);
    refused(e.header() + e.compressed(patched(m, 4, 0xFFFFFFF0u)), "declares 4294967280 bytes",
            128);
  }
  SECTION("the stream inflates beyond what the inner matrix declares") {
    refused(e.header() + e.compressed(patched(m, 4, static_cast<std::uint32_t>(inner_size - 16))),
            "inflates beyond", 128);
    // 64 MiB of zeros behind a 16-byte matrix: stopped at the declared size, not inflated.
    std::string bomb = e.matrix("depth", mat::mxUINT16, {1, 1}, e.element(mat::miUINT16, "ab"));
    bomb.resize(std::size_t{64} << 20, '\0');
    refused(e.header() + e.compressed(bomb), "inflates beyond 64 bytes, the size its matrix", 128);
  }
  SECTION("a stream holding something other than a matrix") {
    refused(e.header() + e.compressed(e.element(mat::miDOUBLE, e.f64(1))),
            "holds a miDOUBLE element, not a matrix", 128);
    refused(e.header() + e.compressed(m + m), "inflates beyond", 128);
    refused(e.header() + e.compressed("abc"), "inflated offset 0: an element tag", 128);
    std::string cut = e.compressed(m);
    cut.resize(cut.size() - 10);
    refused(e.header() + patched(cut, 4, static_cast<std::uint32_t>(cut.size() - 8)),
            "the zlib stream is cut short", 128);
  }
  SECTION("bytes after the stream, a damaged stream") {
    std::string c = e.compressed(m);
    c = patched(c, 4, static_cast<std::uint32_t>(c.size() - 8 + 2)) + "xy";
    refused(e.header() + c, "2 compressed bytes follow the end of the zlib stream", 128);
    std::string d = e.compressed(m);
    d[10] = static_cast<char>(d[10] ^ 0x55);
    CHECK_THROWS_AS(parse_msr_depth_mat(e.header() + d, "bad.mat"), FormatError);
    std::string adler = e.compressed(m);
    adler.back() = static_cast<char>(adler.back() ^ 1);  // the Adler-32 check
    refused(e.header() + adler, "corrupt zlib stream (incorrect data check)", 128);
  }
}

TEST_CASE("matrix sub-elements") {
  const std::string real = e.element(mat::miUINT16, e.u16(1) + e.u16(2));
  SECTION("dimensions") {
    refused(
        e.header() + e.matrix("depth", mat::mxUINT16, {0x7FFFFFFF, 0x7FFFFFFF, 0x7FFFFFFF}, real),
        "the dimensions 2147483647x2147483647x2147483647 overflow", 128 + 24);
    refused(e.header() + e.matrix("depth", mat::mxUINT16, {1, 0xFFFFFFFF}, real),
            "negative dimension", 128 + 24 + 8 + 4);
    refused(e.header() + e.matrix("depth", mat::mxUINT16, {2}, real), "expected 2 to 32", 152);
    refused(e.header() + e.matrix("depth", mat::mxUINT16, {1, 3}, real),
            "holds 4 bytes; its dimensions need 3 values of 2 bytes", 128 + 24 + 16 + 16);
    // Inside a compressed element the inflated offset is given.
    refused(e.header() + e.compressed(e.matrix("depth", mat::mxUINT16, {1, 3}, real)),
            "in the compressed element at byte 128, inflated offset 56: the real part", 128);
    refused(e.header() + e.matrix("depth", mat::mxUINT16, {1, 0, 5}, e.element(mat::miUINT16, "")),
            "'depth' (uint16 1x0x5) is empty", 128);
  }
  SECTION("wrong classes and types") {
    refused(e.header() + e.matrix("depth", mat::mxCHAR, {1, 2}, e.element(16, "hi")),
            "variable 'depth' (char 1x2) is not a 2-D or 3-D real numeric array", 128);
    refused(e.header() + e.matrix("depth", mat::mxCELL, {1, 1}, ""), "(cell 1x1) is not", 128);
    refused(e.header() + e.matrix("depth", mat::mxSPARSE, {2, 2}, ""), "(sparse 2x2) is not", 128);
    refused(e.header() + e.matrix("depth", mat::mxUINT16, {1, 2}, real + real, mat::kComplex),
            "(complex uint16 1x2) is not", 128);
    refused(e.header() + e.matrix("depth", mat::mxUINT8, {1, 2}, e.element(mat::miUINT8, "ab"),
                                  mat::kLogical),
            "(logical uint8 1x2) is not", 128);
    refused(e.header() + e.matrix("depth", mat::mxUINT16, {1, 2}, e.element(mat::miMATRIX, "ab")),
            "is stored as miMATRIX, not a numeric type", 128 + 56);
    refused(e.header() + e.matrix("depth", mat::mxUINT16, {1, 2}, real + real),
            "8 unexpected bytes after the data of 'depth'", 128 + 64);
  }
  SECTION("malformed tags inside the matrix") {
    std::string m = e.matrix("depth", mat::mxUINT16, {1, 2}, real);
    refused(e.header() + patched(m, 8, mat::miINT32), "the array flags must be miUINT32", 136);
    refused(e.header() + patched(m, 12, 4), "the array flags must be 8 bytes", 136);
    refused(e.header() + patched(m, 24, mat::miUINT8), "the dimensions must be miINT32", 152);
    refused(e.header() + patched(m, 40, mat::miUINT16), "the array name must be miINT8", 168);
    refused(e.header() + patched(m, 56, 5 << 16 | mat::miUINT16), "declares 5 bytes (at most 4",
            184);
    refused(e.header() + patched(m, 44, 9), "an element tag (4 bytes) runs past the end", 192);
    refused(e.header() + patched(m, 44, 100), "declares 100 bytes but only 16 remain", 168);
  }
}
