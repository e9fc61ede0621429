#include "gltf/gltf_glb.h"

#include <cstdint>

#include "core/error.h"

namespace puppet::formats::gltf_detail {

namespace {

constexpr std::uint32_t kMagic = 0x46546C67;      // "glTF"
constexpr std::uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t kBinChunk = 0x004E4942;   // "BIN\0"

std::uint32_t u32_at(std::string_view bytes, std::size_t offset) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) {
    v = (v << 8) | static_cast<unsigned char>(bytes[offset + static_cast<std::size_t>(i)]);
  }
  return v;
}

[[noreturn]] void fail_at(const std::string& path, std::size_t byte, const std::string& reason) {
  throw FormatError(Location::at_byte(path, byte), reason);
}

}  // namespace

bool looks_like_glb(std::string_view bytes) {
  return bytes.size() >= 4 && u32_at(bytes, 0) == kMagic;
}

GlbLayout check_glb(const std::string& path, std::string_view bytes) {
  if (bytes.size() < 12) fail_at(path, bytes.size(), "truncated GLB header (12 bytes needed)");
  if (u32_at(bytes, 0) != kMagic) fail_at(path, 0, "not a GLB file (magic is not 'glTF')");
  std::uint32_t version = u32_at(bytes, 4);
  if (version != 2) fail_at(path, 4, "GLB version " + std::to_string(version) + ", expected 2");
  std::uint32_t length = u32_at(bytes, 8);
  if (length > bytes.size()) {
    fail_at(path, bytes.size(),
            "truncated: the header says " + std::to_string(length) + " bytes, the file has " +
                std::to_string(bytes.size()));
  }
  if (length < bytes.size()) {
    fail_at(path, length, "trailing bytes after the GLB length given in the header");
  }

  GlbLayout layout;
  std::size_t at = 12;
  int index = 0;
  while (at < length) {
    if (length - at < 8) fail_at(path, at, "truncated chunk header");
    std::uint32_t chunk_length = u32_at(bytes, at);
    std::uint32_t type = u32_at(bytes, at + 4);
    std::size_t data = at + 8;
    if (chunk_length > length - data) {
      fail_at(path, at,
              "chunk " + std::to_string(index) + " length " + std::to_string(chunk_length) +
                  " runs past the end of the file");
    }
    if (chunk_length % 4 != 0) {
      fail_at(path, at, "chunk " + std::to_string(index) + " length is not a multiple of 4");
    }
    if (index == 0) {
      if (type != kJsonChunk) fail_at(path, at + 4, "the first chunk is not JSON");
      if (chunk_length == 0) fail_at(path, at, "empty JSON chunk");
      layout.json_offset = data;
      layout.json_length = chunk_length;
    } else if (index == 1 && type == kBinChunk) {
      if (chunk_length == 0) fail_at(path, at, "empty BIN chunk");
      layout.has_bin = true;
      layout.bin_offset = data;
      layout.bin_length = chunk_length;
    } else if (type == kJsonChunk || type == kBinChunk) {
      fail_at(path, at + 4, "misplaced or repeated JSON/BIN chunk");
    }  // other chunk types are extensions' business: the spec says to skip them
    at = data + chunk_length;
    ++index;
  }
  if (index == 0) fail_at(path, 12, "GLB has no JSON chunk");
  return layout;
}

}  // namespace puppet::formats::gltf_detail
