#include "usb/replay_bus.h"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <thread>

namespace puppet::drivers::usb {
namespace {

std::atomic<long> g_live_transfers{0};

// One emulated transfer: a buffer for its packets, counted so tests can prove none leaks.
struct ReplayTransfer {
  std::vector<std::vector<std::uint8_t>> packets;
  ReplayTransfer() { ++g_live_transfers; }
  ~ReplayTransfer() { --g_live_transfers; }
  ReplayTransfer(const ReplayTransfer&) = delete;
  ReplayTransfer& operator=(const ReplayTransfer&) = delete;
};

UsbError gone(const DeviceInfo& info) {
  return UsbError(UsbErrorKind::NoDevice, info.describe() + ": device disconnected");
}

class ReplayIsoStream : public IsoStream {
 public:
  ReplayIsoStream(std::shared_ptr<ReplaySlot> slot, ReplayBus* bus, const IsoConfig& config,
                  IsoHandler& handler)
      : slot_(std::move(slot)), bus_(bus), config_(config), handler_(handler) {
    // Submit the whole ring up front, as the libusb implementation does.
    for (int i = 0; i < config_.transfers; ++i) ring_.push_back(std::make_unique<ReplayTransfer>());
    in_flight_ = config_.transfers;
    thread_ = std::thread([this] { run(); });
  }
  ~ReplayIsoStream() override { stop(); }

  void stop() override {
    stop_requested_ = true;
    if (thread_.joinable()) thread_.join();
  }
  bool ended() const override { return ended_; }
  int in_flight() const override { return in_flight_; }

 private:
  // The event loop: complete the oldest transfer, hand its packets over, resubmit it.
  void run() {
    StreamEnd why = StreamEnd::Stopped;
    std::string detail;
    auto due = std::chrono::steady_clock::now();  // when the next transfer completes
    while (true) {
      if (stop_requested_) break;  // cancel: the remaining transfers are reaped below
      if (!slot_->present) {
        why = StreamEnd::Disconnected;
        detail = slot_->info.describe() + " was unplugged";
        break;
      }
      auto transfer = std::move(ring_.front());
      ring_.pop_front();
      bool exhausted = !fill(*transfer);
      bool idle = true;
      for (const auto& p : transfer->packets) {
        handler_.on_packet(p.data(), p.size());
        idle = idle && p.empty();
      }
      // An idle device still takes bus time: don't spin a core on empty transfers.
      if (idle && slot_->options.microframe_us == 0)
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      if (config_.packets_per_transfer > 0 && slot_->options.microframe_us > 0) {
        // On the bus's clock, not after the work: a relative sleep adds the packets' handling
        // to every transfer, which ran a 30 fps camera at 23 fps (measured, sanitized build).
        due += std::chrono::microseconds(slot_->options.microframe_us *
                                         static_cast<unsigned>(config_.packets_per_transfer));
        std::this_thread::sleep_until(due);
      }
      if (exhausted) {
        --in_flight_;  // this one is reaped, not resubmitted
        why = StreamEnd::Exhausted;
        detail = "end of replayed traffic";
        break;
      }
      ring_.push_back(std::move(transfer));  // resubmitted
    }
    // Reap: every transfer still in flight completes (cancelled or "no device") and is freed.
    while (!ring_.empty()) {
      ring_.pop_front();
      --in_flight_;
    }
    ended_ = true;
    handler_.on_end(why, detail);
  }

  // Fills one transfer's packets; false when the model ran out of traffic.
  bool fill(ReplayTransfer& transfer) {
    transfer.packets.resize(static_cast<std::size_t>(config_.packets_per_transfer));
    std::lock_guard<std::mutex> lock(slot_->mutex);
    for (auto& packet : transfer.packets) {
      packet.clear();
      if (!slot_->present) {
        packet.clear();  // the rest of a transfer cut by an unplug arrives empty
        continue;
      }
      if (!slot_->model->next_iso_packet(config_.endpoint, packet)) {
        transfer.packets.resize(static_cast<std::size_t>(&packet - transfer.packets.data()));
        return false;
      }
      if (packet.size() > static_cast<std::size_t>(config_.packet_size)) {
        packet.resize(static_cast<std::size_t>(config_.packet_size));  // babble: host truncates
      }
      if (packet.empty()) continue;
      std::uint64_t n = ++slot_->packets_delivered;
      if (slot_->options.unplug_after_packets != 0 && n >= slot_->options.unplug_after_packets &&
          slot_->present.exchange(false)) {
        bus_->notify_left(slot_->info);
      }
    }
    return true;
  }

  std::shared_ptr<ReplaySlot> slot_;
  ReplayBus* bus_;
  IsoConfig config_;
  IsoHandler& handler_;
  std::deque<std::unique_ptr<ReplayTransfer>> ring_;
  std::atomic<int> in_flight_{0};
  std::atomic<bool> stop_requested_{false};
  std::atomic<bool> ended_{false};
  std::thread thread_;
};

class ReplayDevice : public Device {
 public:
  ReplayDevice(std::shared_ptr<ReplaySlot> slot, ReplayBus* bus)
      : slot_(std::move(slot)), bus_(bus) {}
  ~ReplayDevice() override {
    if (claimed_) slot_->claimed = false;
  }

  const DeviceInfo& info() const override { return slot_->info; }

  void claim_interface(int /*interface_number*/, int /*alt_setting*/) override {
    if (!slot_->present) throw gone(slot_->info);
    if (claimed_) return;
    if (slot_->claimed.exchange(true)) {
      throw UsbError(UsbErrorKind::Busy, slot_->info.describe() + ": interface already claimed");
    }
    claimed_ = true;
  }

  std::size_t control_out(const ControlSetup& setup, const std::uint8_t* data, std::size_t length,
                          unsigned /*timeout_ms*/) override {
    std::vector<std::uint8_t> copy(data, data + length);
    return control(setup, copy.data(), length);
  }
  std::size_t control_in(const ControlSetup& setup, std::uint8_t* data, std::size_t length,
                         unsigned /*timeout_ms*/) override {
    return control(setup, data, length);
  }

  int max_iso_packet_size(std::uint8_t endpoint) override {
    std::lock_guard<std::mutex> lock(slot_->mutex);
    return slot_->model->max_iso_packet_size(endpoint);
  }

  std::unique_ptr<IsoStream> start_iso(const IsoConfig& config, IsoHandler& handler) override {
    if (!slot_->present) throw gone(slot_->info);
    return std::make_unique<ReplayIsoStream>(slot_, bus_, config, handler);
  }

  std::string serial() override {
    if (!slot_->present) throw gone(slot_->info);
    std::lock_guard<std::mutex> lock(slot_->mutex);
    return slot_->model->serial();
  }

 private:
  std::size_t control(const ControlSetup& setup, std::uint8_t* data, std::size_t length) {
    if (!slot_->present) throw gone(slot_->info);
    std::lock_guard<std::mutex> lock(slot_->mutex);
    return slot_->model->control(setup, data, length);
  }

  std::shared_ptr<ReplaySlot> slot_;
  ReplayBus* bus_;
  bool claimed_ = false;
};

}  // namespace

ReplayBus::~ReplayBus() = default;

void ReplayBus::plug(const DeviceInfo& info, std::shared_ptr<DeviceModel> model,
                     ReplayOptions options) {
  auto slot = std::make_shared<ReplaySlot>();
  slot->info = info;
  slot->model = std::move(model);
  slot->options = options;
  HotplugCallback watcher;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = slots_.begin(); it != slots_.end();) {
      // A device that left frees its address for the next one (a replug).
      it = (*it)->info.same_device(info) ? slots_.erase(it) : it + 1;
    }
    slots_.push_back(slot);
    watcher = watcher_;
  }
  if (watcher) watcher(info, Hotplug::Arrived);
}

void ReplayBus::unplug(const DeviceInfo& info) {
  std::shared_ptr<ReplaySlot> slot;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto& s : slots_) {
      if (s->info.same_device(info)) slot = s;
    }
  }
  if (slot && slot->present.exchange(false)) notify_left(info);
}

void ReplayBus::notify_left(const DeviceInfo& info) {
  HotplugCallback watcher;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    watcher = watcher_;
  }
  if (watcher) watcher(info, Hotplug::Left);
}

std::vector<DeviceInfo> ReplayBus::devices() {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<DeviceInfo> out;
  for (const auto& s : slots_) {
    if (s->present) out.push_back(s->info);
  }
  return out;
}

std::unique_ptr<Device> ReplayBus::open(const DeviceInfo& which) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& s : slots_) {
    if (s->present && s->info.same_device(which)) return std::make_unique<ReplayDevice>(s, this);
  }
  throw gone(which);
}

bool ReplayBus::watch(HotplugCallback callback) {
  std::lock_guard<std::mutex> lock(mutex_);
  watcher_ = std::move(callback);
  return true;
}

long ReplayBus::live_transfers() {
  return g_live_transfers;
}

}  // namespace puppet::drivers::usb
