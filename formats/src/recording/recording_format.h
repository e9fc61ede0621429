// puppet's own recording format, binary form: the stream of user frames puppet-run records
// and replays and the trainer learns from. Spec: docs/formats/recording.md.
//
// The file is a run of CRC-checked records after a small header, so a file cut at any byte
// (a killed recorder, a full disk) still gives back every complete frame before the cut,
// with Recording::truncated set. Segments (labels) are records of their own and may be
// appended at any time, so a live recorder never seeks back.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <string_view>

#include "model/recording.h"

namespace puppet::formats {

// Throws FormatError (file, byte offset) for a file that is not a recording, of a major
// version this reader does not read, cut inside its header, or damaged before its last
// record. A file cut after the header is not an error: see Recording::truncated.
Recording parse_recording(std::string_view bytes, const std::string& file_for_errors);
Recording read_recording(const std::string& path);

// Throws std::invalid_argument when the recording breaks a rule of the format (those of
// Recording::validate(), plus finite values within 1e9, valid states, a consistent joint
// set). write_recording replaces `path` atomically (core/files.h).
std::string encode_recording(const Recording& recording);
void write_recording(const std::string& path, const Recording& recording);

// The streaming writer of live recording. Unlike every other writer it writes straight to
// the final path, not through AtomicFile: the point is that a recorder killed mid-way
// leaves a readable file holding every frame it had flushed (read back with
// truncated = true), where a temp file would leave nothing under the final name.
//
// append() and add_segment() encode into a buffer that is written out when it grows past
// 64 KiB and on flush(); flush() hands the bytes to the OS, which keeps them if the process
// dies. close() writes the end record, flushes and fsyncs. A writer destroyed without
// close() writes out its buffer but no end record: the file reads like a cut one.
// Bad arguments throw std::invalid_argument and write nothing; I/O failures throw
// FormatError and leave the writer failed.
class RecordingWriter {
 public:
  RecordingWriter(const std::string& path, const JointSet& joints,
                  const std::map<std::string, std::string>& metadata);
  ~RecordingWriter();
  RecordingWriter(const RecordingWriter&) = delete;
  RecordingWriter& operator=(const RecordingWriter&) = delete;

  void append(const UserFrame& frame);  // times must not go backwards
  // Only over frames already appended, so that every prefix of the file is a valid recording.
  void add_segment(const Segment& segment);
  void flush();
  void close();

  std::size_t frames_written() const { return frames_; }
  const std::string& path() const { return path_; }

 private:
  void write_out();

  std::string path_;
  int fd_ = -1;
  bool failed_ = false;
  std::size_t joint_count_ = 0;
  std::size_t frames_ = 0;
  std::size_t segments_ = 0;
  double last_time_;  // of the last appended frame, for the time-order check
  std::string buffer_;
};

}  // namespace puppet::formats
