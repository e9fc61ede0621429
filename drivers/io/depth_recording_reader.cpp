#include <cstring>

#include "core/error.h"
#include "io/depth_recording.h"
#include "io/depth_recording_layout.h"
#include "recording/crc32.h"
#include "recording/recording_bytes.h"

namespace puppet::drivers::io {
namespace bytes = formats::recording_bytes;
using namespace depth_layout;

namespace {

// Reads fields from a record's payload, failing (not reading past the end) when short.
struct Cursor {
  std::string_view data;
  std::size_t at = 0;
  bool ok = true;
  std::uint64_t uint(int n) {
    if (!ok || data.size() - at < static_cast<std::size_t>(n)) {
      ok = false;
      return 0;
    }
    const std::uint64_t v = bytes::load_uint(data, at, n);
    at += static_cast<std::size_t>(n);
    return v;
  }
  std::string short_string() {
    const std::size_t n = static_cast<std::size_t>(uint(1));
    if (!ok || data.size() - at < n) {
      ok = false;
      return "";
    }
    std::string s(data.substr(at, n));
    at += n;
    return s;
  }
};

}  // namespace

DepthRecordingReader::DepthRecordingReader(const std::string& path) : path_(path) {
  file_.reset(std::fopen(path.c_str(), "rb"));
  if (!file_) fail(0, "cannot open");
  if (std::fseek(file_.get(), 0, SEEK_END) == 0) {
    const long end = std::ftell(file_.get());
    size_ = end > 0 ? static_cast<std::uint64_t>(end) : 0;
  }
  std::rewind(file_.get());
  char signature[sizeof kDepthRecordingSignature];
  if (std::fread(signature, 1, sizeof signature, file_.get()) != sizeof signature) {
    fail(0, "file ends inside the signature: not a depth recording");
  }
  if (std::memcmp(signature, kDepthRecordingSignature, sizeof signature) != 0) {
    fail(0, "not a puppet depth recording (no PUPDEPTH signature)");
  }
  offset_ = sizeof signature;

  char type = 0;
  std::string payload;
  if (read_record(type, payload) != Read::Record) fail(offset_, "file ends inside the header");
  if (type != kHeaderRecord) fail(sizeof signature, "the first record is not the header");
  Cursor c{payload};
  const auto version = c.uint(2);
  if (c.ok && version > kDepthRecordingVersion) {
    fail(sizeof signature, "depth recording version " + std::to_string(version) +
                               " is newer than this reader (" +
                               std::to_string(kDepthRecordingVersion) + ")");
  }
  info_.width = static_cast<int>(c.uint(2));
  info_.height = static_cast<int>(c.uint(2));
  const auto format = c.uint(1);
  const auto source = c.uint(1);
  for (auto& mm : info_.to_mm.mm) mm = static_cast<std::uint16_t>(c.uint(2));
  info_.device = c.short_string();
  info_.serial = c.short_string();
  if (!c.ok) fail(sizeof signature, "header record too short");
  if (version == 0 || format != kPixelFormatRaw11 || info_.width <= 0 || info_.height <= 0 ||
      info_.width > kMaxSide || info_.height > kMaxSide || source < 1 || source > 2) {
    fail(sizeof signature, "header has an invalid version, pixel format, size or table source");
  }
  info_.to_mm.source = static_cast<kinect::DepthToMm::Source>(source);
}

DepthRecordingReader::~DepthRecordingReader() = default;

void DepthRecordingReader::fail(std::uint64_t at, const std::string& reason) const {
  throw formats::FormatError(formats::Location::at_byte(path_, static_cast<std::size_t>(at)),
                             reason);
}

DepthRecordingReader::Read DepthRecordingReader::read_record(char& type, std::string& payload) {
  const std::uint64_t start = offset_;
  if (start == size_) return Read::End;
  unsigned char length_bytes[4];
  if (size_ - start < 4 || std::fread(length_bytes, 1, 4, file_.get()) != 4) return Read::Cut;
  const std::uint64_t body_length =
      bytes::load_uint(std::string_view(reinterpret_cast<const char*>(length_bytes), 4), 0, 4);
  const std::size_t pixels =
      static_cast<std::size_t>(info_.width) * static_cast<std::size_t>(info_.height);
  const std::uint64_t limit = info_.width > 0 ? 1 + kFrameFixedBytes + pixels * 2 : kMaxHeaderBody;
  if (body_length == 0 || body_length > (limit > kMaxHeaderBody ? limit : kMaxHeaderBody)) {
    // A length no record can have: damage, unless it is the garbage tail of a cut write.
    if (size_ - start < 4 + body_length + 4) return Read::Cut;
    fail(start, "record length " + std::to_string(body_length) + " is impossible");
  }
  if (size_ - start < 4 + body_length + 4) return Read::Cut;
  std::string body(static_cast<std::size_t>(body_length), '\0');
  unsigned char crc_bytes[4];
  if (std::fread(body.data(), 1, body.size(), file_.get()) != body.size() ||
      std::fread(crc_bytes, 1, 4, file_.get()) != 4) {
    return Read::Cut;
  }
  const auto crc = static_cast<std::uint32_t>(
      bytes::load_uint(std::string_view(reinterpret_cast<const char*>(crc_bytes), 4), 0, 4));
  offset_ = start + 4 + body_length + 4;
  if (crc != formats::crc32(body)) {
    // The last record of a file whose final write never fully reached the disk reads as a
    // cut; a damaged record with data after it is real corruption.
    if (offset_ == size_) {
      offset_ = start;
      return Read::Cut;
    }
    fail(start, "record CRC mismatch");
  }
  type = body[0];
  payload.assign(body, 1, std::string::npos);
  return Read::Record;
}

bool DepthRecordingReader::next(DepthFrame& frame) {
  while (true) {
    if (truncated_) return false;
    const std::uint64_t start = offset_;
    char type = 0;
    std::string payload;
    const Read r = read_record(type, payload);
    if (r == Read::End) return false;
    if (r == Read::Cut) {
      truncated_ = true;
      truncated_at_ = start;
      return false;
    }
    if (type != kFrameRecord) continue;  // record types a later version adds are skipped
    const std::size_t pixels =
        static_cast<std::size_t>(info_.width) * static_cast<std::size_t>(info_.height);
    if (payload.size() != kFrameFixedBytes + pixels * 2)
      fail(start, "frame record has the wrong size");
    Cursor c{payload};
    frame.width = info_.width;
    frame.height = info_.height;
    frame.number = c.uint(8);
    frame.device_timestamp = static_cast<std::uint32_t>(c.uint(4));
    frame.host_time_s = bytes::bits_to_f64(c.uint(8));
    frame.dropped_before = c.uint(4);
    frame.packets_lost_before = c.uint(4);
    frame.raw.resize(pixels);
    for (auto& v : frame.raw) v = static_cast<std::uint16_t>(c.uint(2) & 0x7FF);
    return true;
  }
}

}  // namespace puppet::drivers::io
