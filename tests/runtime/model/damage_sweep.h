// The random damage the loaders' tests deal out, shared by the model's and the tracker's:
// one to four bytes changed at random places (each by a non-zero xor), optionally resealed
// behind a valid checksum, and a tally of how the loader took each damaged copy.
#pragma once

#include <cstdio>
#include <map>
#include <random>

#include "puppet/puppet.h"
#include "tiny_model.h"

namespace puppet::test {

struct DamageTally {
  std::map<int, int> by_status;
  int opened = 0;
  void print(const char* what) const {
    std::printf("%s: opened %d", what, opened);
    for (const auto& [status, n] : by_status) {
      std::printf(", %s: %d", puppet_status_message(static_cast<puppet_status>(status)), n);
    }
    std::printf("\n");
  }
};

inline void damage_bytes(ModelBytes& bytes, std::mt19937_64& random) {
  const int changes = 1 + static_cast<int>(random() % 4);
  for (int i = 0; i < changes; ++i) {
    const std::size_t at = random() % bytes.size();
    bytes[at] ^= static_cast<std::uint8_t>(1 + random() % 255);
  }
}

// `flips` damaged copies of `good`: `check(bytes)` returns the loader's status (having
// required a clean refusal itself), `opened(bytes, n)` runs the n-th copy that opened.
template <typename Check, typename Opened>
DamageTally damage_sweep(const ModelBytes& good, int flips, std::uint64_t seed,
                         bool behind_checksum, Check check, Opened opened) {
  std::mt19937_64 random(seed);
  DamageTally tally;
  for (int i = 0; i < flips; ++i) {
    ModelBytes bytes = good;
    damage_bytes(bytes, random);
    if (behind_checksum) reseal(bytes);
    const puppet_status status = check(bytes);
    if (status == PUPPET_OK) {
      opened(bytes, ++tally.opened);
    } else {
      ++tally.by_status[status];
    }
  }
  return tally;
}

}  // namespace puppet::test
