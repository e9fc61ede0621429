// `puppet-run MODEL RECORDING --out OUT [--classes FILE.csv]`: the runtime over a recording,
// the character's motion written as BVH, glTF (.gltf, .glb) or CSV by OUT's extension, and
// with --classes the class in force per frame. Frames are replayed at the model's rate: model
// frame k (time t0 + k / rate) takes the latest recorded frame at or before its time, as a
// live sensor's frames reach a runtime that steps at its own rate.
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "command.h"
#include "core/files.h"
#include "inputs/inputs.h"
#include "model/joint_sets.h"
#include "model_file.h"
#include "motion_csv.h"
#include "runtime_frames.h"

namespace puppet::drivers::cli {
namespace {

struct RunArgs {
  std::string model, recording, out, classes;
};

// Refused before any work: the output format by the extension.
void require_output_format(const std::string& path) {
  const std::string ext = formats::extension_of(path);
  if (ext != "csv" && ext != "bvh" && ext != "gltf" && ext != "glb") {
    throw std::runtime_error(path + ": unknown output format '." + ext +
                             "' (use .bvh, .gltf, .glb or .csv)");
  }
}

void write_motion(const std::string& path, const formats::Skeleton& skeleton,
                  const MotionRecorder& recorded, const std::vector<std::string>& class_names) {
  if (formats::extension_of(path) == "csv") {
    write_motion_csv(path, skeleton, recorded.motion(), recorded.classes(), class_names);
  } else {
    formats::save_character(path, skeleton, {recorded.motion()});
  }
}

int run_model(const RunArgs& a) {
  require_output_format(a.out);
  const ModelFile model(a.model);
  Character character(model);
  const formats::Recording recording = formats::load_user_frames(a.recording);
  require_kinect_v1(recording, a.recording);

  puppet_instance* p = character.instance();
  const formats::Skeleton skeleton = character_skeleton(p, puppet_model_name(p));
  std::vector<std::string> class_names;
  for (std::uint32_t k = 0; k < model.info().classes; ++k)
    class_names.push_back(puppet_class_name(p, k));

  constexpr double kRate = 30;  // models/FORMAT.md: the settings' frame rate (the Kinect's)
  MotionRecorder recorded(skeleton, kRate);
  std::vector<std::int32_t> rotations(4 * std::size_t{character.joints()});
  puppet_character_pose pose{};
  pose.rotations_q30 = rotations.data();
  pose.joint_capacity = character.joints();
  const std::vector<std::size_t> order = formats::replay_order(recording, kRate);
  std::chrono::duration<double> stepping{0};
  for (std::size_t f : order) {
    const puppet_user_frame frame = to_runtime_frame(recording.frames[f]);
    const auto start = std::chrono::steady_clock::now();
    const puppet_status status = puppet_step(p, &frame, &pose);
    stepping += std::chrono::steady_clock::now() - start;
    if (status != PUPPET_OK) throw std::runtime_error(puppet_status_message(status));
    recorded.add(pose);
  }

  write_motion(a.out, skeleton, recorded, class_names);
  if (!a.classes.empty()) write_classes_csv(a.classes, recorded.classes(), class_names);

  std::printf("%zu recorded frames -> %zu frames at %.0f fps, %.2f us per frame\n",
              recording.frames.size(), order.size(), kRate,
              order.empty() ? 0.0 : 1e6 * stepping.count() / static_cast<double>(order.size()));
  std::map<int, std::size_t> per_class;
  for (int c : recorded.classes()) ++per_class[c];
  for (const auto& [c, n] : per_class) {
    std::printf("  %-12s %zu frames\n",
                c >= 0 ? class_names[static_cast<std::size_t>(c)].c_str() : "(no class)", n);
  }
  std::printf("motion: %s%s%s\n", a.out.c_str(),
              a.classes.empty() ? "" : ", classes: ", a.classes.c_str());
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
  app.callback([args, &exit_code] {
    if (args->model.empty()) return;  // a subcommand ran, or nothing was asked
    if (args->recording.empty() || args->out.empty()) {
      throw CLI::RequiredError("puppet-run MODEL RECORDING --out OUT");
    }
    exit_code = run_model(*args);
  });
}

}  // namespace puppet::drivers::cli
