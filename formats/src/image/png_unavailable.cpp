// A build without cairo (a board's: PUPPET_LIVE_LOOP, cmake/PuppetLiveDependencies.cmake)
// has no PNG: both calls refuse, naming the file and why, so `puppet-run kinect snapshot`
// ends with exit code 1 and writes nothing. Every other format is there.
#include "image/png.h"

#include "core/error.h"

namespace puppet::formats {
namespace {

[[noreturn]] void no_png(const std::string& path) {
  throw FormatError(Location::whole(path),
                    "this build has no PNG support (built without cairo, libcairo2-dev)");
}

}  // namespace

void write_png(const std::string& path, const RgbImage&) {
  no_png(path);
}

RgbImage read_png(const std::string& path) {
  no_png(path);
}

}  // namespace puppet::formats
