// The binary recording's reader. It walks the records after the file header; how it tells a
// cut file (not an error) from a damaged one (an error) is the spec's "Cuts and damage".
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "core/error.h"
#include "core/files.h"
#include "recording/crc32.h"
#include "recording/recording_bytes.h"
#include "recording/recording_checks.h"
#include "recording/recording_format.h"
#include "recording/recording_layout.h"

namespace puppet::formats {

using namespace recording_layout;
using recording_bytes::bits_to_f64;
using recording_bytes::load_uint;

namespace {

// Reads the fields of one CRC-checked payload. Running out of payload is damage (the
// record said how long it is), reported at the field's byte offset in the file.
class PayloadCursor {
 public:
  PayloadCursor(std::string_view payload, std::size_t file_offset, const std::string& file)
      : payload_(payload), base_(file_offset), file_(file) {}

  std::uint64_t uint(int bytes, const char* what) {
    need(static_cast<std::size_t>(bytes), what);
    const std::uint64_t v = load_uint(payload_, at_, bytes);
    at_ += static_cast<std::size_t>(bytes);
    return v;
  }
  std::int32_t i32(const char* what) {
    const auto u = static_cast<std::uint32_t>(uint(4, what));
    std::int32_t v = 0;
    std::memcpy(&v, &u, sizeof v);
    return v;
  }
  double f64(const char* what) { return bits_to_f64(uint(8, what)); }
  // A length-prefixed string; errors point at its length field.
  std::string string(const char* what) {
    const std::size_t start = at_;
    const std::uint64_t size = uint(4, what);
    if (size > recording_rules::kMaxStringBytes || size > payload_.size() - at_) {
      at_ = start;
      fail(std::string(what) + " claims " + std::to_string(size) + " bytes; " +
           std::to_string(payload_.size() - start - 4) + " are left in the record (at most " +
           std::to_string(recording_rules::kMaxStringBytes) + " allowed)");
    }
    std::string s(payload_.substr(at_, static_cast<std::size_t>(size)));
    at_ += static_cast<std::size_t>(size);
    return s;
  }
  // A count of items that take at least `min_item_bytes` each: checked against what is
  // left before anything is allocated for it.
  std::size_t count(const char* what, std::size_t min_item_bytes, std::size_t max) {
    const std::size_t start = at_;
    const std::uint64_t n = uint(4, what);
    if (n > max || n * min_item_bytes > payload_.size() - at_) {
      at_ = start;
      fail(std::string(what) + " " + std::to_string(n) + " is impossible here");
    }
    return static_cast<std::size_t>(n);
  }
  void expect_end(const char* record) {
    if (at_ != payload_.size()) {
      fail(std::string("the ") + record + " record has " + std::to_string(payload_.size() - at_) +
           " bytes left over");
    }
  }
  std::size_t offset() const { return base_ + at_; }
  [[noreturn]] void fail(const std::string& reason) const {
    throw FormatError(Location::at_byte(file_, offset()), reason);
  }

 private:
  void need(std::size_t bytes, const char* what) {
    if (payload_.size() - at_ < bytes) fail(std::string("the record ends inside ") + what);
  }
  std::string_view payload_;
  std::size_t at_ = 0;
  std::size_t base_;
  const std::string& file_;
};

struct RecordRead {
  enum Kind { Complete, Cut } kind = Cut;
  std::uint8_t type = 0;
  std::string_view payload;
  std::size_t payload_offset = 0;
  std::size_t end = 0;  // offset just past the CRC
};

class Reader {
 public:
  Reader(std::string_view bytes, const std::string& file) : bytes_(bytes), file_(file) {}

  Recording read() {
    read_file_header();
    RecordRead header = next_record();
    if (header.kind == RecordRead::Cut) {
      fail(kFileHeaderBytes,
           "the file ends inside its header record (" + std::to_string(bytes_.size()) + " bytes)");
    }
    if (header.type != kHeader) fail(kFileHeaderBytes, "the first record is not a header record");
    read_header(header);
    pos_ = header.end;
    while (!ended_) {
      if (pos_ == bytes_.size()) {  // cut at a record boundary: no end record
        mark_cut(pos_);
        break;
      }
      RecordRead record = next_record();
      if (record.kind == RecordRead::Cut) {
        mark_cut(pos_);
        break;
      }
      dispatch(record);
      pos_ = record.end;
    }
    try {
      rec_.validate();  // every rule was checked record by record; this is the safety net
    } catch (const std::invalid_argument& e) {
      throw FormatError(Location::whole(file_), e.what());
    }
    return std::move(rec_);
  }

 private:
  [[noreturn]] void fail(std::size_t at, const std::string& reason) const {
    throw FormatError(Location::at_byte(file_, at), reason);
  }

  void mark_cut(std::size_t at) {
    rec_.truncated = true;
    rec_.truncated_at_byte = at;
  }

  void read_file_header() {
    const std::size_t have = std::min(bytes_.size(), sizeof kMagic);
    if (std::memcmp(bytes_.data(), kMagic, have) != 0) {
      fail(0, "not a puppet recording (wrong magic bytes)");
    }
    if (bytes_.size() < kFileHeaderBytes) {
      fail(bytes_.size(),
           "the file ends inside its header (" + std::to_string(bytes_.size()) + " bytes)");
    }
    major_ = static_cast<unsigned>(load_uint(bytes_, 8, 2));
    minor_ = static_cast<unsigned>(load_uint(bytes_, 10, 2));
    const std::string problem = recording_rules::version_problem(major_, minor_);
    if (!problem.empty()) fail(8, problem);
    pos_ = kFileHeaderBytes;
  }

  bool zeros_from(std::size_t at) const {
    for (std::size_t i = at; i < bytes_.size(); ++i) {
      if (bytes_[i] != 0) return false;
    }
    return true;
  }

  // The largest payload a record of this type may have; damage when the length exceeds it.
  std::size_t max_payload(std::uint8_t type, std::size_t at) const {
    switch (type) {
      case kHeader:
      case kFrame:
        return kMaxPayloadBytes;
      case kSegment:
        return kSegmentFixedBytes + recording_rules::kMaxStringBytes;
      case kEnd:
        return kEndPayloadBytes;
      default:
        if (minor_ > recording_rules::kVersionMinor && type != 0) return kMaxPayloadBytes;
        fail(at, "unknown record type " + std::to_string(type) + " in a version " +
                     std::to_string(major_) + "." + std::to_string(minor_) + " file");
    }
  }

  RecordRead next_record() const {
    RecordRead r;
    const std::size_t at = pos_;
    const std::size_t left = bytes_.size() - at;
    // A tail of zero bytes is what a crash leaves when the file's size reached the disk and
    // its data did not: a cut, not damage.
    if (left < kRecordHeadBytes || zeros_from(at)) return r;
    r.type = static_cast<std::uint8_t>(bytes_[at]);
    const std::uint64_t length = load_uint(bytes_, at + 1, 4);
    if (r.type == kFrame && length != frame_payload_bytes(rec_.joints.size())) {
      fail(at + 1, "frame record of " + std::to_string(length) + " bytes; " +
                       std::to_string(rec_.joints.size()) + " joints take " +
                       std::to_string(frame_payload_bytes(rec_.joints.size())));
    }
    if (length > max_payload(r.type, at)) {
      fail(at + 1, "record length " + std::to_string(length) +
                       " is impossible for a record of type " + std::to_string(r.type));
    }
    if (left - kRecordHeadBytes < length + kRecordCrcBytes) return r;  // cut inside it
    r.payload_offset = at + kRecordHeadBytes;
    r.payload = bytes_.substr(r.payload_offset, static_cast<std::size_t>(length));
    r.end = r.payload_offset + static_cast<std::size_t>(length) + kRecordCrcBytes;
    const auto stored = static_cast<std::uint32_t>(load_uint(bytes_, r.end - kRecordCrcBytes, 4));
    const std::uint32_t actual = crc32(bytes_.substr(at, r.end - kRecordCrcBytes - at));
    if (stored != actual) {
      // The last record of the file may be torn by a crash (its length reached the disk,
      // not all its bytes); damage anywhere before it is corruption.
      if (r.end == bytes_.size() && at != kFileHeaderBytes) return RecordRead{};
      fail(at, "record of type " + std::to_string(r.type) + " fails its CRC check (damaged file)");
    }
    r.kind = RecordRead::Complete;
    return r;
  }

  void dispatch(const RecordRead& record) {
    PayloadCursor in(record.payload, record.payload_offset, file_);
    switch (record.type) {
      case kFrame:
        read_frame(in);
        break;
      case kSegment:
        read_segment(in);
        break;
      case kEnd:
        read_end(in);
        if (record.end != bytes_.size()) fail(record.end, "data after the end record");
        ended_ = true;
        break;
      case kHeader:
        fail(pos_, "a second header record");
      default:
        break;  // a record type of a newer minor version: skipped (max_payload allowed it)
    }
  }

  void read_header(const RecordRead& record) {
    PayloadCursor in(record.payload, record.payload_offset, file_);
    const std::size_t kind_at = in.offset();
    const auto kind = static_cast<std::uint8_t>(in.uint(1, "the joint set kind"));
    const std::size_t name_at = in.offset();
    const std::string name = in.string("the joint set's name");
    const std::size_t count_at = in.offset();
    JointSet& joints = rec_.joints;
    if (kind == kBuiltinSet) {
      const JointSet* builtin = builtin_joint_set(name);
      if (!builtin) fail(name_at, "unknown built-in joint set '" + name.substr(0, 40) + "'");
      joints = *builtin;
      const std::uint64_t n = in.uint(4, "the joint count");
      if (n != joints.size()) {
        fail(count_at, "joint set '" + name + "' has " + std::to_string(joints.size()) +
                           " joints, the file says " + std::to_string(n));
      }
    } else if (kind == kCustomSet) {
      joints.name = name;
      const std::size_t n = in.count("joint count", 4 + 4 + 4, recording_rules::kMaxJoints);
      for (std::size_t i = 0; i < n; ++i) {
        joints.names.push_back(in.string("a joint name"));
        joints.parents.push_back(in.i32("a joint's parent"));
        joints.mirror.push_back(in.i32("a joint's mirror"));
      }
      const std::string problem = recording_rules::joint_set_problem(joints);
      if (!problem.empty()) fail(name_at, problem);
    } else {
      fail(kind_at, "unknown joint set kind " + std::to_string(kind));
    }
    const std::size_t entries = in.count("metadata count", 8, record.payload.size());
    for (std::size_t i = 0; i < entries; ++i) {
      const std::size_t at = in.offset();
      std::string key = in.string("a metadata key");
      std::string value = in.string("a metadata value");
      // Written in the map's order: strictly increasing keys, so none repeats.
      if (key.empty() || (!rec_.metadata.empty() && key <= rec_.metadata.rbegin()->first)) {
        fail(at, "metadata key '" + key.substr(0, 40) + "' is empty, repeated or out of order");
      }
      rec_.metadata.emplace_hint(rec_.metadata.end(), std::move(key), std::move(value));
    }
    in.expect_end("header");
  }

  void read_frame(PayloadCursor& in) {
    const std::size_t at = in.offset();
    const std::size_t n = rec_.joints.size();
    UserFrame frame;
    frame.time_s = in.f64("the frame time");
    frame.position_mm.resize(n);
    frame.state.resize(n);
    for (Vec3& p : frame.position_mm) {
      p.x = in.f64("a position");
      p.y = in.f64("a position");
      p.z = in.f64("a position");
    }
    for (std::size_t j = 0; j < n; ++j) {
      frame.state[j] = static_cast<TrackingState>(in.uint(1, "a tracking state"));
    }
    const double earliest = rec_.frames.empty() ? -HUGE_VAL : rec_.frames.back().time_s;
    const std::string problem = recording_rules::frame_problem(frame, n, earliest);
    if (!problem.empty()) fail(at, "frame " + std::to_string(rec_.frames.size()) + ": " + problem);
    rec_.frames.push_back(std::move(frame));
  }

  void read_segment(PayloadCursor& in) {
    const std::size_t at = in.offset();
    Segment s;
    s.label = in.string("a segment label");
    const std::uint64_t first = in.uint(8, "a segment's first frame");
    const std::uint64_t last = in.uint(8, "a segment's last frame");
    in.expect_end("segment");
    // Only over frames already read: every prefix of the file is a valid recording.
    if (first > last || last >= rec_.frames.size()) {
      fail(at, "segment '" + s.label.substr(0, 40) + "' [" + std::to_string(first) + ", " +
                   std::to_string(last) + "] is not over the " +
                   std::to_string(rec_.frames.size()) + " frames before it");
    }
    s.first_frame = static_cast<std::size_t>(first);
    s.last_frame = static_cast<std::size_t>(last);
    rec_.segments.push_back(std::move(s));
  }

  void read_end(PayloadCursor& in) {
    const std::size_t at = in.offset();
    const std::uint64_t frames = in.uint(8, "the frame count");
    const std::uint64_t segments = in.uint(8, "the segment count");
    if (frames != rec_.frames.size() || segments != rec_.segments.size()) {
      fail(at, "the end record counts " + std::to_string(frames) + " frames and " +
                   std::to_string(segments) + " segments; the file holds " +
                   std::to_string(rec_.frames.size()) + " and " +
                   std::to_string(rec_.segments.size()));
    }
  }

  std::string_view bytes_;
  const std::string& file_;
  std::size_t pos_ = 0;
  unsigned major_ = 0;
  unsigned minor_ = 0;
  bool ended_ = false;
  Recording rec_;
};

}  // namespace

Recording parse_recording(std::string_view bytes, const std::string& file_for_errors) {
  return Reader(bytes, file_for_errors).read();
}

Recording read_recording(const std::string& path) {
  return parse_recording(read_file(path), path);
}

}  // namespace puppet::formats
