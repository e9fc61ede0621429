// The edit reading of a fuzz input (fuzz_model.cpp, fuzz_tracker.cpp): a valid file changed
// by the input, read as triples of a 16-bit position (mod the file's size) and a byte to xor
// there, then resealed with a valid checksum, so that the damage reaches the checks after
// the CRC instead of stopping at it.
#pragma once

#include <cstddef>
#include <cstdint>

#include "tiny_model.h"

namespace puppet::fuzz {

inline test::ModelBytes xor_edited(const test::ModelBytes& valid, const std::uint8_t* data,
                                   std::size_t size) {
  test::ModelBytes edited = valid;
  for (std::size_t i = 0; i + 3 <= size; i += 3) {
    const std::size_t at = (std::size_t{data[i]} | (std::size_t{data[i + 1]} << 8)) % edited.size();
    edited[at] ^= data[i + 2];
  }
  test::reseal(edited);
  return edited;
}

}  // namespace puppet::fuzz
