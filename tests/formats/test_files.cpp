#include <catch2/catch.hpp>

#include <filesystem>

#include "core/error.h"
#include "core/files.h"
#include "test_paths.h"

using namespace puppet::formats;
namespace fs = std::filesystem;

static std::size_t files_in(const std::string& dir) {
  std::size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  return n;
}

TEST_CASE("write_file_atomic writes the whole content, read_file reads it back") {
  std::string dir = puppet::test::scratch_dir("files_roundtrip");
  std::string path = dir + "/out.bin";
  std::string bytes("a\0b\r\n", 5);
  write_file_atomic(path, bytes);
  CHECK(read_file(path) == bytes);
  CHECK(files_in(dir) == 1);  // no temp file left
}

TEST_CASE("an AtomicFile that is never committed leaves nothing behind") {
  std::string dir = puppet::test::scratch_dir("files_abandon");
  std::string path = dir + "/out.txt";
  write_file_atomic(path, "old");
  {
    AtomicFile f(path);
    f.write("new but unfinished");
  }
  CHECK(read_file(path) == "old");
  CHECK(files_in(dir) == 1);
}

TEST_CASE("file errors name the path") {
  CHECK_THROWS_WITH(read_file("/nonexistent/x.bvh"), Catch::Contains("/nonexistent/x.bvh"));
  CHECK_THROWS_AS(write_file_atomic("/nonexistent/dir/x.bvh", "x"), FormatError);
}

TEST_CASE("extension_of") {
  CHECK(extension_of("a/b/Fox.GLB") == "glb");
  CHECK(extension_of("a.b/noext") == "");
  CHECK(extension_of("x.tar.gz") == "gz");
}
