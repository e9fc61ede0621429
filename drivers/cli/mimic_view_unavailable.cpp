// A build without SDL2 (a board's live loop: PUPPET_RUNTIME_ONLY + PUPPET_LIVE_LOOP, whose
// arm64 SDL2 is not installed) has no picture: opening one refuses, naming why, so `kinect
// mimic` counts down in the terminal when a display is there and refuses --screenshot. The
// other members are never reached: no view exists to call them on.
#include <stdexcept>

#include "mimic_view.h"

namespace puppet::drivers::cli {

MimicView::MimicView(bool, const std::string&) {
  throw std::runtime_error("this build has no window or picture (built without SDL2, libsdl2-dev)");
}

MimicView::~MimicView() = default;

void MimicView::draw(const MimicPicture&) {}

bool MimicView::closed() {
  return false;
}

void MimicView::save_bmp(const std::string&) const {}

void MimicView::release() {}

}  // namespace puppet::drivers::cli
