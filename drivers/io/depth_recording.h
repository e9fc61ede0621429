// Depth recordings: puppet's own file of raw depth frames, one reader and one writer.
// Spec: docs/drivers/depth-recording.md. A signature, then records of
// [u32 body length][body: u8 type + payload][u32 CRC-32 of body]; a header record first,
// then one record per frame. A file cut at any byte keeps every complete frame before the
// cut; the writer flushes each frame so a killed recorder loses at most the frame in flight.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/files.h"
#include "io/depth_frame.h"
#include "kinect/depth_to_mm.h"

namespace puppet::drivers::io {

constexpr char kDepthRecordingSignature[8] = {'P', 'U', 'P', 'D', 'E', 'P', 'T', 'H'};
constexpr std::uint16_t kDepthRecordingVersion = 1;

struct DepthRecordingInfo {
  int width = 640;
  int height = 480;
  kinect::DepthToMm to_mm;  // the table the frames were taken with
  std::string device;       // e.g. "Kinect for Xbox 360 (model 1414)"
  std::string serial;
};

class DepthRecordingWriter {
 public:
  // Creates "<path>.tmp-XXXXXX" and writes the header; throws formats::FormatError.
  DepthRecordingWriter(const std::string& path, const DepthRecordingInfo& info);
  // Appends and flushes one frame (its size must match the header's); throws FormatError.
  void write(const DepthFrame& frame);
  // Moves the file into place under `path`. Without close() the file is removed on
  // destruction (a crash leaves the temporary, whose complete frames the reader still reads).
  void close();
  std::uint64_t frames_written() const { return frames_; }

 private:
  void write_record(char type, const std::string& payload);
  formats::AtomicFile file_;
  DepthRecordingInfo info_;
  std::uint64_t frames_ = 0;
};

class DepthRecordingReader {
 public:
  // Reads the signature and header: throws formats::FormatError (file, byte) when the file is
  // not a depth recording, is of a newer version, or ends inside its header.
  explicit DepthRecordingReader(const std::string& path);
  ~DepthRecordingReader();
  DepthRecordingReader(const DepthRecordingReader&) = delete;
  DepthRecordingReader& operator=(const DepthRecordingReader&) = delete;

  const DepthRecordingInfo& info() const { return info_; }
  // The next frame; false at the end. A cut last record ends the file too (truncated()).
  // A damaged record with more data after it throws FormatError at its byte offset.
  bool next(DepthFrame& frame);
  bool truncated() const { return truncated_; }
  std::uint64_t truncated_at_byte() const { return truncated_at_; }

 private:
  enum class Read { Record, End, Cut };
  Read read_record(char& type, std::string& payload);
  [[noreturn]] void fail(std::uint64_t at, const std::string& reason) const;

  // Closes the file however the reader ends, a constructor that refuses the file included
  // (its destructor does not run then: a plain FILE* leaked a descriptor per refused file).
  struct CloseFile {
    void operator()(std::FILE* f) const { std::fclose(f); }
  };

  std::string path_;
  std::unique_ptr<std::FILE, CloseFile> file_;
  std::uint64_t size_ = 0;
  std::uint64_t offset_ = 0;
  DepthRecordingInfo info_;
  bool truncated_ = false;
  std::uint64_t truncated_at_ = 0;
};

}  // namespace puppet::drivers::io
