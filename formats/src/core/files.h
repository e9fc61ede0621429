// Whole-file reading and all-or-nothing writing. Every writer in puppet goes through
// AtomicFile, so a failed or interrupted write never leaves a partial file under the
// final name: bytes go to "<path>.tmp-XXXXXX" and are renamed over the target on commit().
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace puppet::formats {

// Reads a whole file; throws FormatError naming the path when it cannot be opened or read.
std::string read_file(const std::string& path);

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);  // throws FormatError when the temp file can't be made
  ~AtomicFile();                          // removes the temp file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(std::string_view bytes);  // throws FormatError on a short write
  void flush();                        // pushes written bytes to the OS (streaming sinks)
  void commit();                       // flush, fsync, rename into place
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  std::string temp_path_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

// Convenience: the whole content at once, atomically.
void write_file_atomic(const std::string& path, std::string_view bytes);

// Throws what writing `path` would (its folder missing or not writable), and leaves nothing
// behind: for commands that write their output only after minutes of work.
void check_writable(const std::string& path);

// Lower-case extension without the dot ("bvh", "glb"); "" when there is none.
std::string extension_of(const std::string& path);

}  // namespace puppet::formats
