#include "mimic_view.h"

#include <SDL.h>

#include <stdexcept>
#include <string>

#include "core/files.h"

namespace puppet::drivers::cli {
namespace {

void set_colour(SDL_Renderer* r, unsigned rgb) {
  SDL_SetRenderDrawColor(r, static_cast<Uint8>(rgb >> 16), static_cast<Uint8>(rgb >> 8),
                         static_cast<Uint8>(rgb), 255);
}

// SDL's lines are one pixel wide: three offset copies make a bone that reads at a distance.
void thick_line(SDL_Renderer* r, const Line2& l) {
  for (int d = -1; d <= 1; ++d) {
    SDL_RenderDrawLine(r, static_cast<int>(l.from.x) + d, static_cast<int>(l.from.y),
                       static_cast<int>(l.to.x) + d, static_cast<int>(l.to.y));
    SDL_RenderDrawLine(r, static_cast<int>(l.from.x), static_cast<int>(l.from.y) + d,
                       static_cast<int>(l.to.x), static_cast<int>(l.to.y) + d);
  }
  const SDL_Rect joint{static_cast<int>(l.to.x) - 3, static_cast<int>(l.to.y) - 3, 7, 7};
  SDL_RenderFillRect(r, &joint);
}

// Digits 0-9 as 3 x 5 cells, one row per 3 bits (top row first): the countdown needs no font.
constexpr unsigned short kDigits[10] = {
    0b111101101101111, 0b010110010010111, 0b111001111100111, 0b111001111001111, 0b101101111001001,
    0b111100111001111, 0b111100111101111, 0b111001010010010, 0b111101111101111, 0b111101111001111};

void draw_number(SDL_Renderer* r, unsigned value, int centre_x, int top, int cell) {
  const std::string text = std::to_string(value);
  const int width = static_cast<int>(text.size()) * 4 * cell - cell;
  int x = centre_x - width / 2;
  for (char c : text) {
    const unsigned bits = kDigits[c - '0'];
    for (int row = 0; row < 5; ++row) {
      for (int col = 0; col < 3; ++col) {
        if (bits >> (14 - (row * 3 + col)) & 1u) {
          const SDL_Rect cell_rect{x + col * cell, top + row * cell, cell, cell};
          SDL_RenderFillRect(r, &cell_rect);
        }
      }
    }
    x += 4 * cell;
  }
}

std::string sdl_error(const std::string& what) {
  return what + ": " + SDL_GetError();
}

}  // namespace

MimicView::MimicView(bool window, const std::string& title) {
  if (window) {
    // puppet-run's own Ctrl-C handling (interrupt.h) must stay: SDL would turn SIGINT into a
    // quit event of its own.
    SDL_SetHint(SDL_HINT_NO_SIGNAL_HANDLERS, "1");
    // The picture is drawn in memory: the window's own framebuffer (X11 shared memory) shows
    // it, with no OpenGL driver loaded to copy it (Mesa's software one holds on to memory
    // until the process ends, which the sanitizers' leak check reports).
    SDL_SetHint(SDL_HINT_FRAMEBUFFER_ACCELERATION, "0");
    if (SDL_InitSubSystem(SDL_INIT_VIDEO) != 0) throw std::runtime_error(sdl_error("SDL video"));
    window_ = SDL_CreateWindow(title.c_str(), SDL_WINDOWPOS_CENTERED, SDL_WINDOWPOS_CENTERED,
                               kWidth, kHeight, SDL_WINDOW_SHOWN);
    if (!window_) {
      SDL_Quit();
      throw std::runtime_error(sdl_error("SDL window"));
    }
    surface_ = SDL_GetWindowSurface(window_);  // the window's framebuffer, SDL's to free
  } else {
    surface_ = SDL_CreateRGBSurfaceWithFormat(0, kWidth, kHeight, 32, SDL_PIXELFORMAT_RGB888);
  }
  // A software renderer on the surface: the same pixels in a window and offscreen, and what
  // the window shows is what save_bmp writes.
  if (surface_) renderer_ = SDL_CreateSoftwareRenderer(surface_);
  if (!renderer_) {
    const std::string why = sdl_error("SDL picture");
    release();
    throw std::runtime_error(why);
  }
}

MimicView::~MimicView() {
  release();
}

void MimicView::release() {
  if (renderer_) SDL_DestroyRenderer(renderer_);
  renderer_ = nullptr;
  if (window_) {
    SDL_DestroyWindow(window_);
    SDL_QuitSubSystem(SDL_INIT_VIDEO);
  } else if (surface_) {
    SDL_FreeSurface(surface_);
  }
  window_ = nullptr;
  surface_ = nullptr;
}

void MimicView::draw(const MimicPicture& p) {
  set_colour(renderer_, kBackground);
  SDL_RenderClear(renderer_);
  set_colour(renderer_, 0x30303C);  // the two panels' divide
  SDL_RenderDrawLine(renderer_, kWidth / 2, 0, kWidth / 2, kHeight - 24);
  set_colour(renderer_, kBone);
  for (const Line2& l : p.character) thick_line(renderer_, l);
  set_colour(renderer_, kPerformer);
  for (const Line2& l : p.performer) thick_line(renderer_, l);

  const SDL_Rect track{10, kHeight - 16, kWidth - 20, 8};
  set_colour(renderer_, 0x3C3C48);
  SDL_RenderFillRect(renderer_, &track);
  const double done = p.progress < 0 ? 0 : (p.progress > 1 ? 1 : p.progress);
  const SDL_Rect bar{track.x, track.y, static_cast<int>(done * track.w), track.h};
  set_colour(renderer_, 0xDCDCDC);
  SDL_RenderFillRect(renderer_, &bar);
  for (unsigned k = 0; k < p.repetition && k < 40; ++k) {
    const SDL_Rect mark{10 + static_cast<int>(k) * 10, kHeight - 24 - 10, 6, 6};
    SDL_RenderFillRect(renderer_, &mark);
  }
  if (p.countdown_s > 0) {
    set_colour(renderer_, 0xF0F0F0);
    draw_number(renderer_, p.countdown_s, kWidth / 4, 20, 12);
  }
  SDL_RenderPresent(renderer_);
  if (window_) SDL_UpdateWindowSurface(window_);
}

bool MimicView::closed() {
  if (!window_) return false;
  SDL_Event e;
  while (SDL_PollEvent(&e)) {
    if (e.type == SDL_QUIT ||
        (e.type == SDL_WINDOWEVENT && e.window.event == SDL_WINDOWEVENT_CLOSE) ||
        (e.type == SDL_KEYDOWN && e.key.keysym.sym == SDLK_ESCAPE)) {
      closed_ = true;
    }
  }
  return closed_;
}

void MimicView::save_bmp(const std::string& path) const {
  // Into memory first, then written atomically as every file puppet writes (core/files.h).
  std::string bytes(static_cast<std::size_t>(1024 + 4 * kWidth * kHeight), '\0');
  SDL_RWops* rw = SDL_RWFromMem(bytes.data(), static_cast<int>(bytes.size()));
  if (!rw || SDL_SaveBMP_RW(surface_, rw, 0) != 0) {
    if (rw) SDL_RWclose(rw);
    throw std::runtime_error(sdl_error(path));
  }
  bytes.resize(static_cast<std::size_t>(SDL_RWtell(rw)));
  SDL_RWclose(rw);
  formats::write_file_atomic(path, bytes);
}

}  // namespace puppet::drivers::cli
