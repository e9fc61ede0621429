// Depth recordings (drivers/io/depth_recording_reader.cpp, docs/drivers/depth-recording.md)
// through the source the live loop replays them with (io/recording_depth_source.h). The
// reader takes a path, so each input is written to one in-memory file (memfd) first.
//
// Beyond the sanitizers: a refusal is a FormatError at a byte offset inside the file; every
// frame has the header's size and 11-bit values; a cut is reported inside the file.
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "core/error.h"
#include "io/recording_depth_source.h"

namespace {

namespace io = puppet::drivers::io;

void require(bool ok) {
  if (!ok) std::abort();
}

// The one in-memory file every input goes through, and its name.
struct MemoryFile {
  int fd = memfd_create("fuzz.pdepth", 0);
  std::string path = "/proc/self/fd/" + std::to_string(fd);

  void hold(const std::uint8_t* data, std::size_t size) {
    require(fd >= 0 && ftruncate(fd, 0) == 0);
    std::size_t done = 0;
    while (done < size) {
      const ssize_t n = pwrite(fd, data + done, size - done, static_cast<off_t>(done));
      require(n > 0);
      done += static_cast<std::size_t>(n);
    }
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static MemoryFile file;
  file.hold(data, size);
  try {
    io::RecordingDepthSource source(file.path);
    const io::DepthRecordingInfo& info = source.info();
    require(info.width >= 1 && info.width <= 4096 && info.height >= 1 && info.height <= 4096);
    const std::size_t pixels = static_cast<std::size_t>(info.width) * info.height;
    io::DepthFrame frame;
    std::uint64_t frames = 0;
    while (source.next(frame, std::chrono::milliseconds(0)) == io::SourceStatus::Frame) {
      require(frame.width == info.width && frame.height == info.height);
      require(frame.raw.size() == pixels);
      for (std::uint16_t v : frame.raw) require(v < 2048);
      ++frames;
    }
    require(frames * (8 + pixels * 2) < size);  // each frame took its bytes of the file
    require(!source.end_reason().empty());
  } catch (const puppet::formats::FormatError& e) {
    require(e.where().has_byte && e.where().byte <= size);
    require(e.where().file == file.path);
  }
  return 0;
}
