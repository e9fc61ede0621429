#include <catch2/catch.hpp>

#include <cstdlib>
#include <random>
#include <vector>

#include "kinect/depth_bits.h"
#include "kinect/depth_to_mm.h"
#include "kinect/iso_packet.h"
#include "kinect/protocol.h"

using namespace puppet::drivers::kinect;

TEST_CASE("11-bit unpacking follows the MSB-first rule of the protocol doc") {
  // Pixel 0 = byte0 << 3 | byte1 >> 5; pixel 1 = (byte1 & 0x1F) << 6 | byte2 >> 2 (§3).
  std::uint8_t packed[11] = {0xAB, 0xCD, 0xEF, 0x12, 0x34, 0x56, 0x78, 0x9A, 0xBC, 0xDE, 0xF0};
  std::uint16_t v[8];
  unpack_depth_11bit(packed, 8, v);
  CHECK(v[0] == ((0xAB << 3) | (0xCD >> 5)));
  CHECK(v[1] == (((0xCD & 0x1F) << 6) | (0xEF >> 2)));
  CHECK(v[2] == (((0xEF & 0x03) << 9) | (0x12 << 1) | (0x34 >> 7)));
  CHECK(v[7] == (((0xDE & 0x07) << 8) | 0xF0));
}

TEST_CASE("pack and unpack are inverse on random values") {
  std::mt19937 rng(7);
  std::vector<std::uint16_t> values(kDepthPixels), back(kDepthPixels);
  for (auto& x : values) x = static_cast<std::uint16_t>(rng() & 0x7FF);
  std::vector<std::uint8_t> packed(kDepth11BitFrameBytes);
  pack_depth_11bit(values.data(), values.size(), packed.data());
  unpack_depth_11bit(packed.data(), values.size(), back.data());
  CHECK(back == values);
}

namespace {

// The rule of §3 read bit by bit, independent of every kernel: pixel k is bits 11k..11k+10.
std::uint16_t read_bits(const std::vector<std::uint8_t>& packed, std::size_t k) {
  unsigned v = 0;
  for (std::size_t bit = k * 11; bit < k * 11 + 11; ++bit) {
    v = v << 1 | (packed[bit / 8] >> (7 - bit % 8) & 1u);
  }
  return static_cast<std::uint16_t>(v);
}

// Every count up to a few vector steps (each remainder of 8, and the vector loops' stops),
// then long odd ones and a whole frame.
std::vector<std::size_t> pixel_counts() {
  std::vector<std::size_t> counts;
  for (std::size_t n = 0; n <= 80; ++n) counts.push_back(n);
  for (std::size_t n : {std::size_t{1001}, std::size_t{4099}, kDepthPixels}) counts.push_back(n);
  return counts;
}

}  // namespace

TEST_CASE("every unpacking kernel reads random bytes as the bit-by-bit rule does") {
  std::mt19937 rng(11);
  for (const UnpackKernel kernel : unpack_kernels_available()) {
    for (const std::size_t pixels : pixel_counts()) {
      INFO(to_string(kernel) << ", " << pixels << " pixels");
      // Exactly the bytes the count takes, on the heap: ASan stops any read past them.
      std::vector<std::uint8_t> packed(packed_11bit_bytes(pixels));
      for (auto& b : packed) b = static_cast<std::uint8_t>(rng());
      std::vector<std::uint16_t> out(pixels + 1, 0xBEEF);  // the last one must stay
      unpack_depth_11bit_with(kernel, packed.data(), pixels, out.data());
      std::size_t wrong = 0;
      for (std::size_t k = 0; k < pixels; ++k) wrong += out[k] != read_bits(packed, k);
      CHECK(wrong == 0);
      CHECK(out[pixels] == 0xBEEF);
    }
  }
}

TEST_CASE("every unpacking kernel inverts the bit-by-bit packer, any pixel count") {
  std::mt19937 rng(13);
  for (const UnpackKernel kernel : unpack_kernels_available()) {
    for (const std::size_t pixels : pixel_counts()) {
      INFO(to_string(kernel) << ", " << pixels << " pixels");
      std::vector<std::uint16_t> values(pixels), back(pixels);
      for (auto& x : values) x = static_cast<std::uint16_t>(rng() & 0x7FF);
      std::vector<std::uint8_t> packed(packed_11bit_bytes(pixels));
      pack_depth_11bit(values.data(), pixels, packed.data());
      if (pixels % 8 != 0) {  // the bits after the last value are zero
        CHECK((packed.back() & (0xFFu >> (pixels * 11 % 8))) == 0);
      }
      unpack_depth_11bit_with(kernel, packed.data(), pixels, back.data());
      CHECK(back == values);
    }
  }
}

TEST_CASE("packet headers: magic, flag nibbles, sequence, little-endian timestamp") {
  PacketHeader h;
  std::uint8_t p[12] = {'R', 'B', 0, 0x75, 0, 0x42, 0, 0, 0x78, 0x56, 0x34, 0x12};
  REQUIRE(parse_packet_header(p, 12, h) == PacketCheck::Ok);
  CHECK(h.stream == 0x70);
  CHECK(h.position == 5);
  CHECK(h.sequence == 0x42);
  CHECK(h.timestamp == 0x12345678u);
  CHECK(parse_packet_header(p, 0, h) == PacketCheck::Empty);
  CHECK(parse_packet_header(p, 11, h) == PacketCheck::TooShort);
  p[1] = 'C';
  CHECK(parse_packet_header(p, 12, h) == PacketCheck::BadMagic);
}

TEST_CASE("raw to millimetres: device calibration and the fallback") {
  DeviceCalibration c{200, 7.5f, 2.4f, 120.0f, 0.1042f};
  const DepthToMm device = depth_table_from_device(c);
  const DepthToMm fallback = depth_table_fallback();
  CHECK(device.mm[2047] == 0);
  CHECK(fallback.mm[2047] == 0);
  // Larger raw = farther, over the working range.
  for (int r = 500; r < 1000; ++r) CHECK(device.mm[r] < device.mm[r + 1]);
  // The two agree to within 10 % where both are meant to hold (about 0.6 .. 3 m).
  for (int r : {500, 700, 800, 900, 950}) {
    const double d = device.mm[r], f = fallback.mm[r];
    INFO("raw " << r << ": device " << d << " mm, fallback " << f << " mm");
    CHECK(std::abs(d - f) < 0.1 * f);
  }
  CHECK(fallback.mm[1100] == 0);  // past the tangent's pole: no reading
  CHECK(device.mm[2046] == kMaxDepthMm);

  std::vector<std::uint8_t> fixed(322, 0), shift = {0, 0, 200, 0};
  CHECK_FALSE(parse_device_calibration(fixed, shift));  // zeros: implausible
  CHECK_FALSE(parse_device_calibration(std::vector<std::uint8_t>(50), shift));
}

TEST_CASE("millimetres to raw: the table run backwards, nearest reading, none out of reach") {
  // The simulated camera's calibration (kinect/sim), and the fallback fit.
  DeviceCalibration c;
  c.const_shift = 200;
  c.emitter_distance_cm = 7.5f;
  c.reference_distance_cm = 120.0f;
  c.reference_pixel_size_mm = 0.1042f;
  for (const DepthToMm& table : {depth_table_from_device(c), depth_table_fallback()}) {
    const std::vector<std::uint16_t> raw = raw_for_mm_table(table);
    REQUIRE(raw.size() == kMaxDepthMm);
    CHECK(raw[0] == kDepthNoReading);
    int nearest = 0, farthest = 0;  // the table's reading range
    for (int r = 0; r < 2047; ++r) {
      const int mm = table.mm[static_cast<std::size_t>(r)];
      if (mm == 0 || mm >= kMaxDepthMm) continue;
      if (nearest == 0) nearest = mm;
      farthest = mm;
    }
    REQUIRE(nearest > 0);
    for (int mm = 1; mm < kMaxDepthMm; ++mm) {
      INFO(mm << " mm");
      const std::uint16_t r = raw[static_cast<std::size_t>(mm)];
      if (mm < nearest || mm > farthest) {
        CHECK(r == kDepthNoReading);
        continue;
      }
      REQUIRE(r < kDepthNoReading);
      // No other reading is nearer to mm than the one chosen.
      const int error = std::abs(table.mm[r] - mm);
      for (int other = 0; other < 2047; ++other) {
        const int v = table.mm[static_cast<std::size_t>(other)];
        if (v == 0 || v >= kMaxDepthMm) continue;
        if (std::abs(v - mm) < error) FAIL("raw " << other << " reads " << v);
      }
    }
  }
}
