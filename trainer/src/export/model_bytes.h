// A model's bytes, on the 8-byte boundary the runtime reads them from.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace puppet::trainer {

class ModelBytes {
 public:
  ModelBytes() = default;
  explicit ModelBytes(std::size_t size) : words_((size + 7) / 8, 0), size_(size) {}

  std::uint8_t* data() { return reinterpret_cast<std::uint8_t*>(words_.data()); }
  const std::uint8_t* data() const { return reinterpret_cast<const std::uint8_t*>(words_.data()); }
  std::size_t size() const { return size_; }
  std::string_view view() const { return {reinterpret_cast<const char*>(data()), size_}; }

 private:
  std::vector<std::uint64_t> words_;  // uint64 storage: 8-byte aligned
  std::size_t size_ = 0;
};

// One section of a written model: its name and content bytes (padding not counted).
struct SectionSize {
  std::string name;
  std::size_t bytes = 0;
};

}  // namespace puppet::trainer
