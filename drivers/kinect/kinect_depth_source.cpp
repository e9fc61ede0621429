#include "kinect/kinect_depth_source.h"

#include <cstdio>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "kinect/depth_bits.h"
#include "kinect/protocol.h"

namespace puppet::drivers::kinect {

// Runs on the transport's event thread: packets in, finished frames queued.
class KinectDepthSource::Handler : public usb::IsoHandler {
 public:
  Handler(std::size_t queue_frames, std::chrono::steady_clock::time_point opened)
      : queue_frames_(queue_frames),
        opened_(opened),
        assembler_(depth_11bit_layout(), [this](const AssembledFrame& f) { on_frame(f); }) {}

  void on_packet(const std::uint8_t* data, std::size_t length) override {
    std::lock_guard<std::mutex> lock(mutex_);
    assembler_.feed(data, length);
  }

  void on_end(usb::StreamEnd why, const std::string& detail) override {
    std::lock_guard<std::mutex> lock(mutex_);
    assembler_.finish();
    ended_ = true;
    why_ = why;
    detail_ = detail;
    ready_.notify_all();
  }

  // Called by the owner before a new stream starts on this handler.
  void restart() {
    std::lock_guard<std::mutex> lock(mutex_);
    ended_ = false;
  }

  io::SourceStatus wait(io::DepthFrame& out, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait_for(lock, timeout, [this] { return !queue_.empty() || ended_; });
    if (!queue_.empty()) {
      // The caller's previous frame is overwritten: its 600 KB buffer is kept for a coming
      // frame, which then needs no allocation (fresh pages, zero-filled) of its own.
      std::swap(out, queue_.front());
      keep_spare(queue_.front().raw);
      queue_.pop_front();
      return io::SourceStatus::Frame;
    }
    return ended_ ? io::SourceStatus::Ended : io::SourceStatus::Timeout;
  }

  bool ended(usb::StreamEnd& why, std::string& detail) const {
    std::lock_guard<std::mutex> lock(mutex_);
    why = why_;
    detail = detail_;
    return ended_;
  }

  void add_stats(LiveSourceStats& s) const {
    std::lock_guard<std::mutex> lock(mutex_);
    s.assembler = assembler_.stats();
    s.dropped_slow_consumer = dropped_slow_consumer_;
  }

 private:
  void on_frame(const AssembledFrame& f) {  // under mutex_, from feed()
    io::DepthFrame frame;
    frame.width = kDepthWidth;
    frame.height = kDepthHeight;
    frame.raw.swap(spare_);
    frame.raw.resize(kDepthPixels);  // nothing to do for a buffer the consumer gave back
    unpack_depth_11bit(f.bytes, kDepthPixels, frame.raw.data());
    frame.device_timestamp = f.timestamp;
    frame.host_time_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - opened_).count();
    frame.number = delivered_++;
    frame.dropped_before = f.dropped_before + pending_consumer_drops_;
    frame.packets_lost_before = f.lost_before;
    pending_consumer_drops_ = 0;
    if (queue_.size() >= queue_frames_) {
      keep_spare(queue_.front().raw);
      queue_.pop_front();  // the consumer is behind: keep the newest frames
      ++dropped_slow_consumer_;
      ++pending_consumer_drops_;
    }
    queue_.push_back(std::move(frame));
    ready_.notify_all();
  }

  // One buffer is enough: in a steady stream the consumer gives back one per frame taken.
  void keep_spare(std::vector<std::uint16_t>& raw) {
    if (raw.capacity() > spare_.capacity()) spare_.swap(raw);
  }

  std::size_t queue_frames_;
  std::chrono::steady_clock::time_point opened_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  FrameAssembler assembler_;
  std::deque<io::DepthFrame> queue_;
  std::vector<std::uint16_t> spare_;  // a delivered frame's buffer, for the next frame
  std::uint64_t delivered_ = 0;
  std::uint64_t dropped_slow_consumer_ = 0;
  std::uint64_t pending_consumer_drops_ = 0;
  bool ended_ = false;
  usb::StreamEnd why_ = usb::StreamEnd::Stopped;
  std::string detail_;
};

KinectDepthSource::KinectDepthSource(usb::Bus& bus, LiveSourceOptions options)
    : bus_(bus), options_(std::move(options)), opened_(std::chrono::steady_clock::now()) {
  if (options_.queue_frames == 0) options_.queue_frames = 1;
  handler_ = std::make_unique<Handler>(options_.queue_frames, opened_);
  open_and_start();
}

KinectDepthSource::~KinectDepthSource() {
  stop();
}

void KinectDepthSource::open_and_start() {
  std::vector<KinectUnit> units = find_kinects(bus_);
  const KinectUnit* chosen = nullptr;
  for (const auto& unit : units) {
    if (options_.serial.empty() || read_serial(bus_, unit) == options_.serial) {
      chosen = &unit;
      break;
    }
  }
  if (!chosen) {
    throw std::runtime_error(options_.serial.empty()
                                 ? "no Kinect found (looked for camera 045e:02ae / 045e:02bf)"
                                 : "no Kinect with serial " + options_.serial);
  }
  auto camera = std::make_unique<KinectCamera>(bus_.open(chosen->camera), chosen->model);
  camera->init();
  to_mm_ = camera->depth_to_mm();
  handler_->restart();
  camera->start_depth(*handler_, options_.transfers, options_.packets_per_transfer);
  camera_ = std::move(camera);
}

bool KinectDepthSource::try_reconnect() {
  camera_.reset();  // reaps the dead stream's transfers and closes the handle
  try {
    open_and_start();
  } catch (const std::exception&) {
    camera_.reset();
    return false;  // not back yet (or not ready): try again on the next call
  }
  ++reconnects_;
  if (options_.notice) {
    const double away =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - unplugged_at_).count();
    char text[96];
    std::snprintf(text, sizeof text, "Kinect is back after %.1f s away; depth stream resumed",
                  away);
    options_.notice(text);
  }
  return true;
}

io::SourceStatus KinectDepthSource::next(io::DepthFrame& frame, std::chrono::milliseconds timeout) {
  if (!camera_ && !(options_.reconnect && !stopped_)) return io::SourceStatus::Ended;
  if (camera_) {
    const io::SourceStatus status = handler_->wait(frame, timeout);
    if (status != io::SourceStatus::Ended) return status;
    if (!options_.reconnect || stopped_ || !disconnected()) return status;
    unplugged_at_ = std::chrono::steady_clock::now();
    if (options_.notice) options_.notice("Kinect unplugged; waiting for it to come back");
    camera_.reset();
  }
  // Waiting for the device: one attempt per call, so the caller keeps control (Ctrl-C).
  if (try_reconnect()) return io::SourceStatus::Timeout;
  std::this_thread::sleep_for(std::min(timeout, std::chrono::milliseconds(250)));
  return io::SourceStatus::Timeout;
}

std::string KinectDepthSource::end_reason() const {
  usb::StreamEnd why;
  std::string detail;
  if (!handler_->ended(why, detail)) return "";
  if (why == usb::StreamEnd::Disconnected)
    return "Kinect unplugged during streaming (" + detail + ")";
  return std::string("depth stream ended: ") + usb::to_string(why) +
         (detail.empty() ? "" : " (" + detail + ")");
}

bool KinectDepthSource::disconnected() const {
  usb::StreamEnd why;
  std::string detail;
  return handler_->ended(why, detail) && why == usb::StreamEnd::Disconnected;
}

LiveSourceStats KinectDepthSource::stats() const {
  LiveSourceStats s;
  handler_->add_stats(s);
  s.reconnects = reconnects_;
  return s;
}

void KinectDepthSource::stop() {
  stopped_ = true;
  if (camera_) camera_->stop_depth();
}

}  // namespace puppet::drivers::kinect
