// `puppet-run kinect record USER.rec --tracker TRACKER [--label NAME] [--seconds N]
// [--countdown N] [--simulate DEPTH]`: the sensor's depth through the tracker (the live loop,
// live_loop.h, over kinect_feed.h) into a user recording the trainer reads, one user frame
// per sensor frame at its time. The countdown's frames go through the tracker (it learns the
// empty room from them) but are not recorded; the take's first frame is at time 0. The file
// is written whole, atomically, when the take ends (--seconds, the simulated file's end, an
// unplug or Ctrl-C). Reference: docs/cli.md ("puppet-run kinect record").
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "command.h"
#include "kinect_take.h"
#include "recording/recording_format.h"

namespace puppet::drivers::cli {
namespace {

struct TakeArgs {
  std::string out, tracker, label, seconds, countdown = "3";
  SimulateArgs simulate;
};

// The loop's frames after the countdown as the take's user frames, times from the take's
// first frame (the host clock's at each frame's assembly).
class TakeRecorder : public TrackedFrameSink {
 public:
  TakeRecorder(const Countdown& countdown, const std::string& label)
      : countdown_(countdown), label_(label) {}

  void take(const puppet_user_frame& user, std::uint64_t number, std::uint64_t,
            double time_s) override {
    if (countdown_.running(number)) return;
    if (frames.empty()) {
      start_ = time_s;
      std::fprintf(stderr, "puppet-run: recording%s%s (Ctrl-C stops)\n", label_.empty() ? "" : " ",
                   label_.c_str());
    }
    frames.push_back(io::user_frame_of(user, time_s - start_));
  }
  void finish() override {}  // the command writes the file once the sensor is stopped
  std::string status() const override { return label_; }

  std::vector<formats::UserFrame> frames;

 private:
  const Countdown& countdown_;
  std::string label_;
  double start_ = 0;
};

void record_take(const KinectOptions& k, const TakeArgs& a) {
  // Everything that can be refused is refused before the sensor starts.
  check_take_output(a.out, a.label, "kinect record");
  const double countdown_s = parse_seconds("--countdown", a.countdown, true);
  const double take_s = a.seconds.empty() ? 0 : parse_seconds("--seconds", a.seconds, false);
  KinectTake kinect(k, a.tracker);

  const double fps = kinect.fps();
  const Countdown countdown(countdown_s, fps);
  LiveOptions options;
  if (take_s > 0) {
    const auto take = static_cast<std::uint64_t>(std::max(1L, std::lround(take_s * fps)));
    options.max_frames = countdown.frames() + take;
  }
  TakeRecorder recorder(countdown, a.label);
  const LiveResult r = kinect.run(recorder, options);

  formats::Recording take = kinect.recording(std::move(recorder.frames));
  if (!take.frames.empty()) {
    if (!a.label.empty()) take.segments.push_back({a.label, 0, take.frames.size() - 1});
    formats::write_recording(a.out, take);  // a stop at any point leaves the file whole
    if (r.interrupted) {
      std::fprintf(stderr, "puppet-run: interrupted after %zu frames recorded; %s written\n",
                   take.frames.size(), a.out.c_str());
    }
    print_take(take, a.out, countdown);
  }
  kinect.finish(r);  // the sensor's counts; an unplug ends with its exit code
  if (take.frames.empty()) {
    throw std::runtime_error(std::string(r.interrupted ? "interrupted" : "the depth ended") +
                             " during the countdown: nothing recorded, " + a.out + " not written");
  }
}

}  // namespace

void add_kinect_record(CLI::App& kinect, const std::shared_ptr<KinectOptions>& options,
                       int& exit_code) {
  auto args = std::make_shared<TakeArgs>();
  CLI::App* record = kinect.add_subcommand(
      "record", "record the tracked user to a user recording the trainer reads");
  record->add_option("USER", args->out, "the user recording to write (.rec)")->required();
  record->add_option("--tracker", args->tracker, "the tracker file that turns depth into a user")
      ->required();
  record->add_option("--label", args->label, "one labelled segment over the whole take");
  record->add_option("--seconds", args->seconds,
                     "stop after N seconds of recording (default: Ctrl-C)");
  record->add_option("--countdown", args->countdown,
                     "seconds of countdown before recording starts (default 3; 0 none)");
  args->simulate.add_to(*record);
  record->callback([args, options, &exit_code] {
    const KinectOptions k = args->simulate.apply(*options);
    exit_code = exit_code_of("puppet-run kinect", [&] { record_take(k, *args); });
  });
}

}  // namespace puppet::drivers::cli
