#include "live_loop.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "io/tracker_input.h"
#include "status_line.h"

namespace puppet::drivers::cli {
namespace {

using Clock = std::chrono::steady_clock;

int tracked(const puppet_user_frame& user) {
  int n = 0;
  for (std::size_t j = 0; j < PUPPET_USER_JOINTS; ++j) n += user.tracking[j] == PUPPET_TRACKED;
  return n;
}

class CharacterSink : public TrackedFrameSink {
 public:
  CharacterSink(CharacterRun& run, int steps) : run_(run), steps_(steps) {}
  void take(const puppet_user_frame& user, std::uint64_t number, std::uint64_t,
            double time_s) override {
    for (int s = 0; s < steps_; ++s) run_.step(user);
    run_.emit(static_cast<std::uint32_t>(number), time_s);
  }
  void finish() override { run_.finish(); }
  std::string status() const override { return run_.class_name(); }

 private:
  CharacterRun& run_;
  int steps_;
};

}  // namespace

int steps_per_depth_frame(double nominal_fps) {
  if (!(nominal_fps > 0)) return 1;
  return std::max(1, static_cast<int>(std::lround(kModelRate / nominal_fps)));
}

LiveResult run_live_loop(io::DepthFeed& feed, io::TrackerSession& tracker, CharacterRun& run,
                         const LiveOptions& options, const std::atomic<bool>& stop) {
  CharacterSink sink(run, steps_per_depth_frame(feed.nominal_fps()));
  return run_tracked_loop(feed, tracker, sink, options, stop);
}

LiveResult run_tracked_loop(io::DepthFeed& feed, io::TrackerSession& tracker,
                            TrackedFrameSink& sink, const LiveOptions& options,
                            const std::atomic<bool>& stop) {
  LiveResult r;
  r.steps_per_frame = steps_per_depth_frame(feed.nominal_fps());
  const bool pace = options.realtime && !feed.live();
  StatusLine status;
  io::TrackerInput depth;
  Clock::duration tracking{};
  Clock::time_point first{};
  double first_time = 0, last_time = 0;
  while (!stop && !sink.done() && (options.max_frames == 0 || r.frames < options.max_frames)) {
    // A short wait keeps Ctrl-C responsive while a sensor waits for its device.
    const io::SourceStatus got = feed.next(depth, std::chrono::milliseconds(200));
    if (got == io::SourceStatus::Timeout) continue;
    if (got == io::SourceStatus::Ended) {
      r.feed_ended = true;
      r.end_reason = feed.end_reason();
      break;
    }
    // The feed's own times, never backwards (a host clock step in a recording would be).
    if (r.frames == 0) first_time = last_time = depth.time_s;
    const double t = std::max(depth.time_s, last_time) - first_time;
    last_time = t + first_time;
    if (pace) {
      if (r.frames == 0) first = Clock::now();
      std::this_thread::sleep_until(
          first + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t)));
    }
    const auto start = Clock::now();
    const puppet_user_frame user = tracker.step(depth);
    tracking += Clock::now() - start;
    r.dropped += depth.dropped_before;
    sink.take(user, r.frames, r.frames + r.dropped, t);

    const int joints = user.user_present ? tracked(user) : 0;
    r.with_user += user.user_present ? 1 : 0;
    r.tracked_joints += static_cast<std::uint64_t>(joints);
    ++r.frames;
    status.update(r.frames, joints, sink.status(), r.dropped);
  }
  r.interrupted = stop;
  sink.finish();  // an interrupted run writes its files whole, as a finished one does
  if (r.frames > 0) {
    r.tracker_ms =
        std::chrono::duration<double, std::milli>(tracking).count() / static_cast<double>(r.frames);
  }
  return r;
}

void print_live_summary(const LiveResult& r, double fps, const CharacterRun& run) {
  std::printf(
      "%llu depth frames at %.0f fps -> %llu frames (%d runtime steps each), "
      "%.2f us per step, tracker %.2f ms per frame\n",
      static_cast<unsigned long long>(r.frames), fps, static_cast<unsigned long long>(r.frames),
      r.steps_per_frame, run.step_us(), r.tracker_ms);
  std::printf(
      "a user in %llu frames, %.1f joints tracked per frame, %llu frames dropped\n",
      static_cast<unsigned long long>(r.with_user),
      r.frames == 0 ? 0.0 : static_cast<double>(r.tracked_joints) / static_cast<double>(r.frames),
      static_cast<unsigned long long>(r.dropped));
  run.print_summary();
}

}  // namespace puppet::drivers::cli
