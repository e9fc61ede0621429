// A depth file as the frames a Kinect's camera sends: 640 x 480 raw 11-bit values of a camera
// with a given raw-to-mm table, for the simulated Kinect (kinect/sim) to put on the bus as
// isochronous packets, so the whole live path runs on recorded depth without a sensor.
//
// Each reading goes to millimetres (a depth recording's raw through its own table, an MSR
// map's counts at its scale) and back to the camera's raw value nearest it
// (kinect::raw_for_mm_table); no reading stays none (2047). A 320 x 240 map (MSR) is doubled
// to 640 x 480, each pixel a 2 x 2 block, which the tracker halves back. MSR maps have their
// background cut, which a sensor never does: the camera first shows kLeadInFrames frames of
// an empty room (no reading anywhere), so the tracker learns that room and not the person,
// as at a kiosk before a visitor walks in. The camera sends 30 frames a second: a file taken
// at a lower rate (MSR's 15) has each frame sent round(30 / rate) times, so the person moves
// at the speed they moved.
#pragma once

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "io/tracker_input.h"
#include "kinect/depth_to_mm.h"

namespace puppet::drivers::io {

class SimulatedSensorFrames {
 public:
  static constexpr std::size_t kLeadInFrames = 60;  // 2 s, beyond any tracker's 30-frame learning

  // Opens the file and reads its first frame: a damaged file, no frames, or a size other
  // than 640 x 480 or 320 x 240 is refused here (formats::FormatError, std::runtime_error).
  SimulatedSensorFrames(const std::string& path, const kinect::DepthToMm& camera,
                        double msr_mm_per_count = formats::kMsrMillimetresPerCount);

  // kinect::sim::FrameSupplier: the next frame's values; false at the end of the file, or on
  // an error reading it (error() says which). Never throws: it runs on the bus's thread.
  bool next(std::vector<std::uint16_t>& values);

  std::size_t lead_in() const { return lead_in_; }
  int repeats() const { return repeats_; }  // times each file frame is sent
  std::size_t file_frames() const;          // the file's frames sent so far
  std::string error() const;

 private:
  void convert(const TrackerInput& frame, std::vector<std::uint16_t>& values) const;

  DepthFileInput input_;
  std::vector<std::uint16_t> raw_for_mm_;
  TrackerInput pending_;  // the first frame, read at open
  bool have_pending_ = false;
  int width_ = 0, height_ = 0;  // the first frame's, which every frame must keep
  std::size_t lead_in_ = 0, lead_in_sent_ = 0;
  int repeats_ = 1, repeated_ = 0;   // the current frame sent repeated_ times so far
  std::vector<std::uint16_t> last_;  // ... as these values
  mutable std::mutex mutex_;         // error_ and sent_ are read by the caller's thread
  std::string error_;
  std::size_t sent_ = 0;
};

// A depth file's frame (320 x 240 or 640 x 480, millimetres or raw with its table) as the
// camera's 640 x 480 raw values for the millimetres-to-raw table `raw_for_mm`
// (kinect::raw_for_mm_table): what the simulated camera sends, and what a test writes into a
// depth recording of a scene it composes.
void to_camera_values(const TrackerInput& frame, const std::vector<std::uint16_t>& raw_for_mm,
                      std::vector<std::uint16_t>& values);

}  // namespace puppet::drivers::io
