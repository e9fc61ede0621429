// `puppet-run kinect record USER.rec --tracker TRACKER [--label NAME] [--keys NAME,...]
// [--seconds N] [--countdown N] [--simulate DEPTH]`: the sensor's depth through the tracker
// (the live loop, live_loop.h, over kinect_feed.h) into a user recording the trainer reads,
// one user frame per sensor frame at its time. The countdown's frames go through the tracker
// (it learns the empty room from them) but are not recorded; the take's first frame is at
// time 0. With --keys, keys 0-9 on stdin mark segments while recording (take_segments.h,
// key_input.h); --label labels the frames no key's segment covers. The file is written
// whole, atomically, when the take ends (--seconds, the simulated file's end, an unplug or
// Ctrl-C). Reference: docs/cli.md ("puppet-run kinect record").
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <unistd.h>

#include "command.h"
#include "core/files.h"
#include "interrupt.h"
#include "io/tracker_session.h"
#include "key_input.h"
#include "kinect_feed.h"
#include "live_loop.h"
#include "model/joint_sets.h"
#include "recording/recording_checks.h"
#include "recording/recording_format.h"
#include "take_segments.h"

namespace puppet::drivers::cli {
namespace {

struct TakeArgs {
  std::string out, tracker, label, seconds, countdown = "3", simulate;
  std::string keys;
  bool with_keys = false;  // --keys given (even as "", which is refused)
  double mm_per_count = formats::kMsrMillimetresPerCount;
};

// A number of seconds from the command line: finite, at most a day, above 0 (or 0 when
// `zero_ok`); std::invalid_argument naming the option otherwise, so it ends with exit 1.
double parse_seconds(const char* option, const std::string& text, bool zero_ok) {
  char* end = nullptr;
  const double v = text.empty() ? NAN : std::strtod(text.c_str(), &end);
  if (!std::isfinite(v) || end != text.c_str() + text.size() || v < 0 || (v == 0 && !zero_ok) ||
      v > 86400) {
    throw std::invalid_argument(std::string(option) + " " + text + ": give a number of seconds " +
                                (zero_ok ? "from 0" : "above 0") + " to 86400");
  }
  return v;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// One line for the performer on stderr. On a terminal it starts by going back over the
// status line (status_line.h), padded past its width, so the status line is not left
// half-overwritten; the status line is rewritten below it at its next update.
void tell(const std::string& line) {
  if (::isatty(STDERR_FILENO) == 1) {
    std::fprintf(stderr, "\rpuppet-run: %-68s\n", line.c_str());
  } else {
    std::fprintf(stderr, "puppet-run: %s\n", line.c_str());
  }
}

// The loop's frames after the countdown as the take's user frames, times from the take's
// first frame; the countdown announced on stderr once a second. With keys, what stdin holds
// is taken at every frame, countdown included, and stamped with the take's frame the loop is
// at (0 during the countdown: a key pressed then starts its segment with the take).
class TakeRecorder : public TrackedFrameSink {
 public:
  TakeRecorder(std::uint64_t countdown_frames, double fps, const std::string& label, KeyInput* keys,
               KeySegments& segments)
      : countdown_(countdown_frames),
        fps_(static_cast<std::uint64_t>(std::lround(fps))),
        label_(label),
        keys_(keys),
        segments_(segments) {}

  void take(const puppet_user_frame& user, std::uint64_t number, double time_s) override {
    if (number == 0 && keys_) tell_keys();
    if (number < countdown_) {
      const std::uint64_t left = countdown_ - number;
      if (number == 0 || left % fps_ == 0) {
        tell("recording in " + std::to_string((left + fps_ - 1) / fps_) + " s");
      }
    } else if (frames.empty()) {
      start_ = time_s;
      tell("recording" + (label_.empty() ? "" : " " + label_) + " (Ctrl-C stops)");
    }
    if (keys_) {
      const double at = frames.empty() ? 0 : time_s - start_;
      for (char key : keys_->take()) {
        if (const std::string said = segments_.key(key, frames.size(), at); !said.empty()) {
          tell(said);
        }
      }
    }
    if (number >= countdown_) frames.push_back(io::user_frame_of(user, time_s - start_));
  }
  void finish() override {}  // the command writes the file once the sensor is stopped
  std::string status() const override {
    const std::string open = segments_.open_label();
    return open.empty() ? label_ : open;
  }

  std::vector<formats::UserFrame> frames;

 private:
  void tell_keys() const {
    std::string line = "keys";
    for (std::size_t k = 0; k < segments_.labels().size(); ++k) {
      line += " " + std::to_string(k + 1) + " " + segments_.labels()[k] + ",";
    }
    tell(line + " 0 ends a segment");
  }

  std::uint64_t countdown_, fps_;
  std::string label_;
  KeyInput* keys_;
  KeySegments& segments_;
  double start_ = 0;
};

void print_take(const formats::Recording& r, const std::string& path, double countdown_s,
                std::uint64_t countdown_frames) {
  const io::UserCounts users = io::count_users(r);
  std::printf(
      "%s: %zu frames, %.2f s, after a %g s countdown (%llu frames not recorded); a user in "
      "%zu, %.1f joints tracked per frame\n",
      path.c_str(), r.frames.size(), r.frames.back().time_s, countdown_s,
      static_cast<unsigned long long>(countdown_frames), users.present,
      users.tracked_per_frame(r.frames.size()));
  for (const formats::Segment& s : r.segments) {
    std::printf("segment \"%s\": frames %zu to %zu, %.2f to %.2f s\n", s.label.c_str(),
                s.first_frame, s.last_frame, r.frames[s.first_frame].time_s,
                r.frames[s.last_frame].time_s);
  }
}

void record_take(const KinectOptions& k, const TakeArgs& a) {
  // Everything that can be refused is refused before the sensor starts.
  if (!ends_with(a.out, ".rec")) {
    throw std::invalid_argument(a.out + ": kinect record writes a user recording (.rec)");
  }
  const double countdown_s = parse_seconds("--countdown", a.countdown, true);
  const double take_s = a.seconds.empty() ? 0 : parse_seconds("--seconds", a.seconds, false);
  if (const std::string p = formats::recording_rules::segment_problem({a.label, 0, 0}, 1);
      !p.empty()) {
    throw std::invalid_argument("--label: " + p);  // refused now, not after the take
  }
  KeySegments segments(a.with_keys ? parse_key_labels(a.keys) : std::vector<std::string>{});
  formats::check_writable(a.out);
  io::TrackerSession tracker(a.tracker);
  KinectFeed kinect(k);

  const double fps = kinect.feed().nominal_fps();
  const auto countdown = static_cast<std::uint64_t>(std::lround(countdown_s * fps));
  LiveOptions options;
  if (take_s > 0) {
    const auto take = static_cast<std::uint64_t>(std::max(1L, std::lround(take_s * fps)));
    options.max_frames = countdown + take;
  }
  LiveResult r;
  std::vector<formats::UserFrame> frames;
  {
    const InterruptGuard interrupt;
    // Stdin is only read (and a terminal only changed) when keys were asked for, and the
    // terminal is put back however the loop ends.
    std::optional<KeyInput> keys;
    if (a.with_keys) keys.emplace();
    TakeRecorder recorder(countdown, fps, a.label, keys ? &*keys : nullptr, segments);
    r = run_tracked_loop(kinect.feed(), tracker, recorder, options, interrupt.flag());
    frames = std::move(recorder.frames);
  }
  kinect.stop();

  formats::Recording take;
  take.joints = formats::kinect_v1();
  take.metadata["source"] = k.simulate_depth.empty()
                                ? (k.simulate ? "simulated Kinect" : "Kinect v1")
                                : "simulated Kinect playing " + k.simulate_depth;
  take.metadata["tracker"] = a.tracker;
  take.metadata["fps_nominal"] = std::to_string(fps);
  take.frames = std::move(frames);
  if (!take.frames.empty()) {
    take.segments = segments.segments(take.frames.size(), a.label);
    formats::write_recording(a.out, take);  // a stop at any point leaves the file whole
    if (r.interrupted) {
      std::fprintf(stderr, "puppet-run: interrupted after %zu frames recorded; %s written\n",
                   take.frames.size(), a.out.c_str());
    }
    print_take(take, a.out, countdown_s, countdown);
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
  record->add_option("--label", args->label,
                     "label the take (with --keys: the frames outside the keys' segments)");
  CLI::Option* keys = record->add_option(
      "--keys", args->keys, "NAME,NAME,...: keys 1-9 start a segment so labelled, 0 ends it");
  record->add_option("--seconds", args->seconds,
                     "stop after N seconds of recording (default: Ctrl-C)");
  record->add_option("--countdown", args->countdown,
                     "seconds of countdown before recording starts (default 3; 0 none)");
  record->add_option("--simulate", args->simulate,
                     "a simulated Kinect whose USB traffic plays this depth file");
  record->add_option("--mm-per-count", args->mm_per_count, "MSR depth maps' millimetres per count")
      ->check(CLI::Range(0.1, 100.0));
  record->callback([args, options, keys, &exit_code] {
    args->with_keys = keys->count() > 0;
    KinectOptions k = *options;
    if (!args->simulate.empty()) {
      k.simulate = true;
      k.simulate_depth = args->simulate;
      k.mm_per_count = args->mm_per_count;
    }
    exit_code = exit_code_of("puppet-run kinect", [&] { record_take(k, *args); });
  });
}

}  // namespace puppet::drivers::cli
