#include <catch2/catch.hpp>

#include "recording/crc32.h"

using puppet::formats::crc32;

TEST_CASE("crc32 gives the standard check values") {
  CHECK(crc32("") == 0u);
  CHECK(crc32("123456789") == 0xCBF43926u);  // the CRC-32/ISO-HDLC check value
  CHECK(crc32("The quick brown fox jumps over the lazy dog") == 0x414FA339u);
  CHECK(crc32(std::string_view("\0\0\0\0", 4)) == 0x2144DF1Cu);
}

TEST_CASE("crc32 continues over pieces") {
  const std::string all = "recording records are checked";
  for (std::size_t cut = 0; cut <= all.size(); ++cut) {
    CHECK(crc32(all.substr(cut), crc32(all.substr(0, cut))) == crc32(all));
  }
}
