#include "core/files.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fcntl.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "core/error.h"

namespace puppet::formats {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw FormatError(Location::whole(path), std::string("cannot open: ") + std::strerror(errno));
  }
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw FormatError(Location::whole(path), "read error");
  return bytes.str();
}

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  temp_path_ = path_ + ".tmp-XXXXXX";
  int fd = mkstemp(temp_path_.data());
  if (fd < 0) {
    throw FormatError(Location::whole(path_),
                      std::string("cannot create output: ") + std::strerror(errno));
  }
  file_ = fdopen(fd, "wb");
  if (!file_) {
    ::close(fd);
    ::unlink(temp_path_.c_str());
    throw FormatError(Location::whole(path_), "cannot open output stream");
  }
}

AtomicFile::~AtomicFile() {
  if (file_) std::fclose(file_);
  if (!committed_) ::unlink(temp_path_.c_str());
}

void check_writable(const std::string& path) {
  const AtomicFile probe(path);  // made and, uncommitted, removed again
}

void AtomicFile::write(std::string_view bytes) {
  if (bytes.empty()) return;
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_) != bytes.size()) {
    throw FormatError(Location::whole(path_), std::string("write failed: ") + std::strerror(errno));
  }
}

void AtomicFile::flush() {
  if (std::fflush(file_) != 0) {
    throw FormatError(Location::whole(path_), std::string("write failed: ") + std::strerror(errno));
  }
}

void AtomicFile::commit() {
  flush();
  ::fsync(fileno(file_));
  // The temp file was made 0600 by mkstemp; give it the usual permissions of a new file.
  mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fileno(file_), 0666 & ~mask);
  std::fclose(file_);
  file_ = nullptr;
  if (std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    throw FormatError(Location::whole(path_),
                      std::string("cannot rename into place: ") + std::strerror(errno));
  }
  committed_ = true;
}

void write_file_atomic(const std::string& path, std::string_view bytes) {
  AtomicFile out(path);
  out.write(bytes);
  out.commit();
}

std::string extension_of(const std::string& path) {
  auto slash = path.find_last_of('/');
  auto dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string ext = path.substr(dot + 1);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace puppet::formats
