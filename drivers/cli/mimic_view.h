// `puppet-run kinect mimic`'s picture, drawn with SDL2 (Debian's libsdl2): the character's
// clip as a stick figure on the left, the tracked performer on the right, a bar along the
// bottom for the clip's progress, and during the countdown its seconds as a large digit. In a
// window on the display, or, with no display, offscreen, so that --screenshot still has a
// picture to save. Nothing in it decides timing: the command says what to draw at each frame.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "stick_figure.h"

struct SDL_Window;
struct SDL_Surface;
struct SDL_Renderer;

namespace puppet::drivers::cli {

struct MimicPicture {
  std::vector<Line2> character, performer;
  double progress = 0;       // of the clip, 0 to 1
  unsigned countdown_s = 0;  // seconds left in the countdown; 0 once the clip plays
  unsigned repetition = 0;   // from 0; shown as that many marks beside the bar
};

class MimicView {
 public:
  static constexpr int kWidth = 800, kHeight = 450;
  // The character's colour (bones), the performer's, the background: tests look for them.
  static constexpr unsigned kBone = 0xFFA028, kPerformer = 0x50C8FF, kBackground = 0x14141C;

  // A window titled `title` when `window` (SDL could not open one: std::runtime_error with
  // SDL's reason), else an offscreen picture of the same size.
  MimicView(bool window, const std::string& title);
  ~MimicView();
  MimicView(const MimicView&) = delete;
  MimicView& operator=(const MimicView&) = delete;

  bool windowed() const { return window_ != nullptr; }
  Box character_box() const { return {0, 0, kWidth / 2.0, kHeight - 24.0}; }
  Box performer_box() const { return {kWidth / 2.0, 0, kWidth / 2.0, kHeight - 24.0}; }

  void draw(const MimicPicture& picture);
  // True once the window was closed or Escape pressed (never offscreen).
  bool closed();
  // The picture last drawn, as a BMP; std::runtime_error naming the file when it fails.
  void save_bmp(const std::string& path) const;

 private:
  void release();
  SDL_Window* window_ = nullptr;
  SDL_Surface* surface_ = nullptr;  // the window's own, or the offscreen one (owned)
  SDL_Renderer* renderer_ = nullptr;
  bool closed_ = false;
};

}  // namespace puppet::drivers::cli
