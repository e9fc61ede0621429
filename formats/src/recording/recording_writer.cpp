// The binary recording's writers: encode_recording / write_recording for a whole recording
// and RecordingWriter for live recording. Both emit records through the same encoders, so a
// streamed file and an encoded one are byte-for-byte the same for the same calls.
#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

#include "core/error.h"
#include "core/files.h"
#include "recording/crc32.h"
#include "recording/recording_bytes.h"
#include "recording/recording_checks.h"
#include "recording/recording_format.h"
#include "recording/recording_layout.h"

namespace puppet::formats {

using namespace recording_bytes;
using namespace recording_layout;
using recording_rules::require;

namespace {

void put_record(std::string& out, RecordType type, std::string_view payload) {
  const std::size_t start = out.size();
  put_u8(out, type);
  put_u32(out, static_cast<std::uint32_t>(payload.size()));
  out.append(payload);
  put_u32(out, crc32(std::string_view(out).substr(start)));
}

// Magic, version and the header record: everything before the first frame.
std::string file_start(const JointSet& joints, const std::map<std::string, std::string>& metadata) {
  require(recording_rules::joint_set_problem(joints));
  require(recording_rules::metadata_problem(metadata));
  std::string payload;
  const bool builtin = builtin_joint_set(joints.name) != nullptr;
  put_u8(payload, builtin ? kBuiltinSet : kCustomSet);
  put_string(payload, joints.name);
  put_u32(payload, static_cast<std::uint32_t>(joints.size()));
  if (!builtin) {
    for (std::size_t i = 0; i < joints.size(); ++i) {
      put_string(payload, joints.names[i]);
      put_i32(payload, joints.parents[i]);
      put_i32(payload, joints.mirror[i]);
    }
  }
  put_u32(payload, static_cast<std::uint32_t>(metadata.size()));
  for (const auto& [key, value] : metadata) {
    put_string(payload, key);
    put_string(payload, value);
  }
  if (payload.size() > kMaxPayloadBytes) {
    throw std::invalid_argument("the joint set and metadata take " +
                                std::to_string(payload.size()) + " bytes (at most " +
                                std::to_string(kMaxPayloadBytes) + ")");
  }
  std::string out(reinterpret_cast<const char*>(kMagic), sizeof kMagic);
  put_uint(out, recording_rules::kVersionMajor, 2);
  put_uint(out, recording_rules::kVersionMinor, 2);
  put_record(out, kHeader, payload);
  return out;
}

// The frame is checked by the caller.
void put_frame(std::string& out, const UserFrame& frame) {
  std::string payload;
  payload.reserve(frame_payload_bytes(frame.position_mm.size()));
  put_f64(payload, frame.time_s);
  for (const Vec3& p : frame.position_mm) {
    put_f64(payload, p.x);
    put_f64(payload, p.y);
    put_f64(payload, p.z);
  }
  for (TrackingState s : frame.state) put_u8(payload, static_cast<std::uint8_t>(s));
  put_record(out, kFrame, payload);
}

void put_segment(std::string& out, const Segment& segment) {
  std::string payload;
  put_string(payload, segment.label);
  put_u64(payload, segment.first_frame);
  put_u64(payload, segment.last_frame);
  put_record(out, kSegment, payload);
}

void put_end(std::string& out, std::size_t frames, std::size_t segments) {
  std::string payload;
  put_u64(payload, frames);
  put_u64(payload, segments);
  put_record(out, kEnd, payload);
}

}  // namespace

std::string encode_recording(const Recording& recording) {
  require(recording_rules::recording_problem(recording));
  std::string out = file_start(recording.joints, recording.metadata);
  // Each segment goes right after the frames it covers (and the segments before it, so the
  // order of Recording::segments is kept): a cut file keeps every label it can.
  std::size_t next_segment = 0;
  const auto& segments = recording.segments;
  for (std::size_t f = 0; f < recording.frames.size(); ++f) {
    put_frame(out, recording.frames[f]);
    while (next_segment < segments.size() && segments[next_segment].last_frame <= f) {
      put_segment(out, segments[next_segment++]);
    }
  }
  put_end(out, recording.frames.size(), segments.size());
  return out;
}

void write_recording(const std::string& path, const Recording& recording) {
  write_file_atomic(path, encode_recording(recording));
}

// ---------------------------------------------------------------------------------------

static constexpr std::size_t kWriteOutBytes = 64 * 1024;

RecordingWriter::RecordingWriter(const std::string& path, const JointSet& joints,
                                 const std::map<std::string, std::string>& metadata)
    : path_(path), joint_count_(joints.size()), last_time_(-HUGE_VAL) {
  buffer_ = file_start(joints, metadata);  // checks the arguments before the file exists
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd_ < 0) {
    throw FormatError(Location::whole(path_),
                      std::string("cannot create recording: ") + std::strerror(errno));
  }
  // The header goes out at once: from here on the file is a readable (empty) recording.
  write_out();
}

RecordingWriter::~RecordingWriter() {
  if (fd_ < 0) return;
  try {
    if (!failed_) write_out();
  } catch (const FormatError&) {
    // A destructor cannot report; the file reads as cut where the write failed.
  }
  ::close(fd_);
}

static void require_open(int fd, bool failed, const std::string& path) {
  if (fd < 0) throw std::logic_error("recording writer for " + path + " is closed");
  if (failed) throw std::logic_error("recording writer for " + path + " failed earlier");
}

void RecordingWriter::append(const UserFrame& frame) {
  require_open(fd_, failed_, path_);
  const std::string problem = recording_rules::frame_problem(frame, joint_count_, last_time_);
  if (!problem.empty()) {
    throw std::invalid_argument("frame " + std::to_string(frames_) + ": " + problem);
  }
  put_frame(buffer_, frame);
  last_time_ = frame.time_s;
  ++frames_;
  if (buffer_.size() >= kWriteOutBytes) write_out();
}

void RecordingWriter::add_segment(const Segment& segment) {
  require_open(fd_, failed_, path_);
  require(recording_rules::segment_problem(segment, frames_));
  put_segment(buffer_, segment);
  ++segments_;
  if (buffer_.size() >= kWriteOutBytes) write_out();
}

void RecordingWriter::flush() {
  require_open(fd_, failed_, path_);
  write_out();
}

void RecordingWriter::close() {
  if (fd_ < 0) return;
  require_open(fd_, failed_, path_);
  put_end(buffer_, frames_, segments_);
  write_out();
  const bool synced = ::fsync(fd_) == 0;
  const int sync_errno = errno;
  const bool closed = ::close(fd_) == 0;
  fd_ = -1;
  if (!synced || !closed) {
    failed_ = true;
    throw FormatError(Location::whole(path_), std::string("cannot finish recording: ") +
                                                  std::strerror(synced ? errno : sync_errno));
  }
}

void RecordingWriter::write_out() {
  std::size_t done = 0;
  while (done < buffer_.size()) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, buffer_.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      failed_ = true;
      throw FormatError(Location::whole(path_),
                        std::string("write failed: ") + std::strerror(n < 0 ? errno : ENOSPC));
    }
    done += static_cast<std::size_t>(n);
  }
  buffer_.clear();
}

}  // namespace puppet::formats
