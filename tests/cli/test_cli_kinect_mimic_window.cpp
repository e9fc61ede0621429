// puppet-run kinect mimic's window on a real X server: Xvfb (Debian's xvfb, scripts/setup.sh)
// started by the test on a display of its own, the command run with DISPLAY pointing at it.
// The window path runs (SDL's X11 window, drawn every sensor frame) and --screenshot saves
// what it shows: the character's bones in their colour, the tracked performer beside them,
// and a different pose at two times of the clip. Skipped, saying so, where Xvfb is absent.
#include <catch2/catch.hpp>

#include <SDL.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "cli_runner.h"
#include "mimic_inputs.h"
#include "test_paths.h"

using namespace puppet;
namespace fs = std::filesystem;

namespace {

constexpr unsigned kBone = 0xFFA028, kPerformer = 0x50C8FF;  // drivers/cli/mimic_view.h

// An Xvfb server on a free display number, stopped when this goes.
class VirtualDisplay {
 public:
  VirtualDisplay() {
    for (int n = 90 + static_cast<int>(::getpid() % 50); n < 200; ++n) {
      const std::string socket = "/tmp/.X11-unix/X" + std::to_string(n);
      if (fs::exists(socket) || fs::exists("/tmp/.X" + std::to_string(n) + "-lock")) continue;
      name_ = ":" + std::to_string(n);
      pid_ = ::fork();
      if (pid_ == 0) {
        const char* argv[] = {kXvfb,         name_.c_str(), "-screen", "0",
                              "1024x768x24", "-nolisten",   "tcp",     nullptr};
        std::freopen("/dev/null", "w", stderr);
        ::execv(kXvfb, const_cast<char* const*>(argv));
        std::_Exit(127);
      }
      for (int i = 0; i < 200 && !fs::exists(socket); ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
      if (fs::exists(socket)) return;
      stop();
    }
    name_.clear();
  }
  ~VirtualDisplay() { stop(); }
  const std::string& name() const { return name_; }
  static bool available() { return ::access(kXvfb, X_OK) == 0; }

 private:
  void stop() {
    if (pid_ > 0) {
      ::kill(pid_, SIGTERM);
      ::waitpid(pid_, nullptr, 0);
    }
    pid_ = -1;
  }
  static constexpr const char* kXvfb = "/usr/bin/Xvfb";
  std::string name_;
  pid_t pid_ = -1;
};

struct Picture {
  int width = 0, height = 0;
  std::vector<unsigned> rgb;  // 0xRRGGBB, row-major
  std::size_t count(unsigned colour) const {
    std::size_t n = 0;
    for (unsigned p : rgb) n += p == colour;
    return n;
  }
};

Picture read_bmp(const std::string& path) {
  Picture p;
  SDL_Surface* loaded = SDL_LoadBMP(path.c_str());
  INFO(path << ": " << SDL_GetError());
  REQUIRE(loaded != nullptr);
  SDL_Surface* rgb = SDL_ConvertSurfaceFormat(loaded, SDL_PIXELFORMAT_RGB888, 0);
  SDL_FreeSurface(loaded);
  REQUIRE(rgb != nullptr);
  p.width = rgb->w;
  p.height = rgb->h;
  for (int y = 0; y < rgb->h; ++y) {
    const auto* row =
        reinterpret_cast<const Uint32*>(static_cast<const Uint8*>(rgb->pixels) + y * rgb->pitch);
    for (int x = 0; x < rgb->w; ++x) p.rgb.push_back(row[x] & 0xFFFFFFu);
  }
  SDL_FreeSurface(rgb);
  return p;
}

}  // namespace

TEST_CASE("kinect mimic under Xvfb: the window shows the clip and the performer") {
  if (!VirtualDisplay::available()) {
    WARN("skipped: /usr/bin/Xvfb is absent (scripts/setup.sh installs xvfb)");
    return;
  }
  const test::MimicInputs in =
      test::mimic_inputs("cli_kinect_mimic_window", "cli_kinect_mimic_window");
  const VirtualDisplay display;
  REQUIRE(!display.name().empty());
  ::setenv("DISPLAY", display.name().c_str(), 1);

  // The ears at rest (the clip's start) and raised (its middle), each from its own take.
  auto take = [&](const std::string& at, const std::string& name) {
    const std::string picture = in.dir + "/" + name + ".bmp";
    const test::RunResult run = test::run_tool(
        "puppet-run", {"kinect", "mimic", in.character + "#EarsUp", in.dir + "/" + name + ".rec",
                       "--tracker", in.tracker, "--simulate", in.depth, "--countdown", "2",
                       "--screenshot", picture, "--screenshot-at", at});
    INFO(run.out << run.err);
    REQUIRE(run.exit_code == 0);
    CHECK_THAT(run.err, Catch::Contains("the clip plays in a window"));
    CHECK_THAT(run.out, Catch::Contains("screenshot: " + picture));
    REQUIRE(fs::exists(picture));
    return read_bmp(picture);
  };
  const Picture rest = take("0", "rest");
  const Picture raised = take("1.5", "raised");
  ::unsetenv("DISPLAY");

  for (const Picture* p : {&rest, &raised}) {
    CHECK(p->width == 800);
    CHECK(p->height == 450);
    CHECK(p->count(kBone) > 300);       // the critter's bones
    CHECK(p->count(kPerformer) > 300);  // the person the tracker found, on the right
  }
  // The bones are on the left half, the performer on the right.
  std::size_t bone_left = 0, performer_right = 0;
  for (int y = 0; y < raised.height; ++y) {
    for (int x = 0; x < raised.width; ++x) {
      const unsigned c = raised.rgb[static_cast<std::size_t>(y * raised.width + x)];
      bone_left += c == kBone && x < raised.width / 2;
      performer_right += c == kPerformer && x >= raised.width / 2;
    }
  }
  CHECK(bone_left == raised.count(kBone));
  CHECK(performer_right == raised.count(kPerformer));
  // Two moments of the clip, two poses: the ears' pixels moved.
  std::size_t moved = 0;
  for (std::size_t i = 0; i < rest.rgb.size(); ++i) {
    moved += (rest.rgb[i] == kBone) != (raised.rgb[i] == kBone);
  }
  CHECK(moved > 100);
}
