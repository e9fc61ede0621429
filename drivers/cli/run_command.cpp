// `puppet-run MODEL RECORDING [--out OUT] [--classes FILE.csv] [--osc HOST:PORT] [--realtime]`
// `[--tracker TRACKER]`: the runtime over a recording (with --tracker: a depth file, tracked
// first, io/tracker_session.h), each step's output frame fed to every sink asked for
// (io/motion_sink.h): --out writes the character's motion as BVH, glTF (.gltf, .glb) or CSV
// by OUT's extension, --classes the class in force per frame, --osc streams each frame as one
// OSC bundle over UDP (io/osc_sink.h has the addresses). At least one of --out and --osc.
// Frames are replayed at the model's rate: model frame k (time t0 + k / rate) takes the
// latest recorded frame at or before its time, as a live sensor's frames reach a runtime
// that steps at its own rate. With --realtime frame k goes out at k / rate seconds after the
// first (steady clock), so a renderer sees live speed; without it, as fast as they come.
// Every sink is opened before the first step (the OSC target resolved, the files' folders
// checked), so bad arguments fail before any work; the time per frame counts puppet_step
// alone.
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "command.h"
#include "inputs/inputs.h"
#include "io/motion_file_sink.h"
#include "io/osc_sink.h"
#include "io/tracker_session.h"
#include "model_file.h"
#include "runtime_frames.h"

namespace puppet::drivers::cli {
namespace {

struct RunArgs {
  std::string model, recording, out, classes, osc, tracker;
  bool realtime = false;
};

// The user frames: the recording as it is, or with --tracker the depth file tracked first
// (the same frames `puppet-run track` would write).
formats::Recording user_frames(const RunArgs& a) {
  if (a.tracker.empty()) return formats::load_user_frames(a.recording);
  io::TrackerSession tracker(a.tracker);
  io::DepthFileInput depth(a.recording);
  return io::track_depth_file(tracker, depth, a.tracker);
}

void print_summary(const RunArgs& a, const io::OscSink* osc) {
  if (!a.out.empty()) {
    std::printf("motion: %s%s%s\n", a.out.c_str(),
                a.classes.empty() ? "" : ", classes: ", a.classes.c_str());
  } else if (!a.classes.empty()) {
    std::printf("classes: %s\n", a.classes.c_str());
  }
  if (osc) {
    std::printf("osc: %s, %llu bundles sent", a.osc.c_str(),
                static_cast<unsigned long long>(osc->sent()));
    if (osc->failed() > 0) {
      std::printf(", %llu refused (nothing listening)",
                  static_cast<unsigned long long>(osc->failed()));
    }
    std::printf("\n");
  }
}

int run_model(const RunArgs& a) {
  // The sinks first: a bad HOST:PORT, an unknown host or format, or a folder that cannot be
  // written fails here, before the run.
  std::vector<std::unique_ptr<io::MotionSink>> sinks;
  io::OscSink* osc = nullptr;
  if (!a.osc.empty()) {
    auto sink = std::make_unique<io::OscSink>(a.osc);
    osc = sink.get();
    sinks.push_back(std::move(sink));
  }
  const ModelFile model(a.model);
  Character character(model);
  puppet_instance* p = character.instance();
  const formats::Skeleton skeleton = character_skeleton(p, puppet_model_name(p));
  constexpr double kRate = 30;  // models/FORMAT.md: the settings' frame rate (the Kinect's)
  if (!a.out.empty()) sinks.push_back(std::make_unique<io::MotionFileSink>(a.out, skeleton, kRate));
  if (!a.classes.empty()) sinks.push_back(std::make_unique<io::ClassesFileSink>(a.classes));

  const formats::Recording recording = user_frames(a);
  require_kinect_v1(recording, a.recording);
  std::vector<std::int32_t> rotations(4 * std::size_t{character.joints()});
  puppet_character_pose pose{};
  pose.rotations_q30 = rotations.data();
  pose.joint_capacity = character.joints();
  const std::vector<std::size_t> order = formats::replay_order(recording, kRate);
  std::map<int, std::size_t> per_class;
  std::chrono::duration<double> stepping{0};
  using Clock = std::chrono::steady_clock;
  const Clock::time_point first = Clock::now();
  for (std::size_t k = 0; k < order.size(); ++k) {
    if (a.realtime) {
      std::this_thread::sleep_until(
          first + std::chrono::duration_cast<Clock::duration>(
                      std::chrono::duration<double>(static_cast<double>(k) / kRate)));
    }
    const puppet_user_frame frame = to_runtime_frame(recording.frames[order[k]]);
    const auto start = Clock::now();
    const puppet_status status = puppet_step(p, &frame, &pose);
    stepping += Clock::now() - start;
    if (status != PUPPET_OK) throw std::runtime_error(puppet_status_message(status));
    const io::CharacterFrame out =
        character_frame(p, skeleton, pose, static_cast<std::uint32_t>(k), kRate);
    for (const auto& sink : sinks) sink->add(out);
    ++per_class[pose.class_index];
  }
  for (const auto& sink : sinks) sink->finish();

  std::printf("%zu recorded frames -> %zu frames at %.0f fps, %.2f us per frame\n",
              recording.frames.size(), order.size(), kRate,
              order.empty() ? 0.0 : 1e6 * stepping.count() / static_cast<double>(order.size()));
  for (const auto& [c, n] : per_class) {
    const char* name = c >= 0 ? puppet_class_name(p, static_cast<std::uint32_t>(c)) : nullptr;
    std::printf("  %-12s %zu frames\n", name ? name : "(no class)", n);
  }
  print_summary(a, osc);
  return 0;
}

}  // namespace

void add_run(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RunArgs>();
  app.add_option("model", args->model, "A model file (puppet-train fit -o)");
  app.add_option("recording", args->recording,
                 "User frames: a recording (.rec, .csv) or a Kinect v1 dataset file");
  app.add_option("--out", args->out, "The character's motion: .bvh, .gltf, .glb or .csv");
  app.add_option("--classes", args->classes, "Also write frame,class per frame to this CSV");
  app.add_option("--osc", args->osc,
                 "Stream each frame as one OSC bundle over UDP to HOST:PORT (docs/cli.md)");
  app.add_option("--tracker", args->tracker,
                 "RECORDING is depth (.pdepth, MSR .mat): track it with this tracker file first");
  app.add_flag("--realtime", args->realtime,
               "Send the frames at the model's rate (30 fps), not as fast as they come");
  app.callback([args, &exit_code] {
    if (args->model.empty()) return;  // a subcommand ran, or nothing was asked
    if (args->recording.empty()) throw CLI::RequiredError("puppet-run MODEL RECORDING");
    if (args->out.empty() && args->osc.empty()) {
      throw CLI::RequiredError(
          "puppet-run MODEL RECORDING: --out OUT or --osc HOST:PORT (or both)");
    }
    exit_code = run_model(*args);
  });
}

}  // namespace puppet::drivers::cli
