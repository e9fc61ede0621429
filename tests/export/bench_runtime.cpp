// bench_runtime: the runtime on the real Husky project (tests/training/husky_project.h)
// against the trainer's double path. Prints the model's and the workspace's bytes, the time
// per frame of both (the double path: user_channels + each regression's evaluate, then
// FeatureExtractor, svm-scale + PCA and libsvm's own svm_predict_values, then ClassSwitch),
// the instructions per frame of puppet_step (valgrind callgrind, counting inside puppet_step
// only), and the export check's class agreement and worst angle error.
// Not a test: timings vary with the machine and its load.
//
//   bench_runtime              everything (callgrind when valgrind is on the PATH)
//   bench_runtime --steps MODEL FRAMES.rec   steps only (what callgrind runs)
#include <libsvm/svm.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "classify/features.h"
#include "classify/switching.h"
#include "core/files.h"
#include "export/export_model.h"
#include "fit/user_angles.h"
#include "husky_project.h"
#include "inputs/inputs.h"
#include "model/joint_sets.h"
#include "project/project.h"
#include "puppet/puppet.h"
#include "recorded_frame.h"
#include "test_paths.h"
#include "training/fit_project.h"

using namespace puppet;
using Clock = std::chrono::steady_clock;

namespace {

struct Runtime {
  std::vector<std::uint64_t> model, workspace;
  std::size_t model_size = 0;
  puppet_instance* instance = nullptr;
  std::vector<std::int32_t> rotations;
  puppet_character_pose pose{};

  explicit Runtime(const std::string& bytes) {
    model_size = bytes.size();
    model.assign((model_size + 7) / 8, 0);
    std::memcpy(model.data(), bytes.data(), model_size);
    size_t w = 0;
    if (puppet_workspace_size(model.data(), model_size, &w) != PUPPET_OK) std::abort();
    workspace.assign((w + 7) / 8, 0);
    if (puppet_instance_init(workspace.data(), w, model.data(), model_size, &instance) != PUPPET_OK)
      std::abort();
    puppet_model_info info;
    puppet_instance_info(instance, &info);
    rotations.assign(4 * std::size_t{info.character_joints}, 0);
    pose.rotations_q30 = rotations.data();
    pose.joint_capacity = info.character_joints;
  }
  int step(const puppet_user_frame& f) {
    if (puppet_step(instance, &f, &pose) != PUPPET_OK) std::abort();
    return pose.class_index;
  }
};

// The trained SVM as libsvm's own model struct, so the double path runs svm_predict_values.
struct LibsvmModel {
  svm_model model{};
  std::vector<std::vector<svm_node>> nodes;
  std::vector<svm_node*> sv;
  std::vector<std::vector<double>> coef;
  std::vector<double*> coef_rows;
  std::vector<double> rho;
  std::vector<int> labels, counts;

  explicit LibsvmModel(const trainer::SvmModel& m) {
    const int n = static_cast<int>(m.support_vectors()), dims = static_cast<int>(m.dims());
    for (int s = 0; s < n; ++s) {
      std::vector<svm_node> v;
      for (int d = 0; d < dims; ++d) v.push_back({d + 1, m.sv(s, d)});
      v.push_back({-1, 0});
      nodes.push_back(v);
    }
    for (auto& v : nodes) sv.push_back(v.data());
    for (Eigen::Index r = 0; r < m.coef.rows(); ++r) {
      coef.emplace_back(static_cast<std::size_t>(n));
      for (int s = 0; s < n; ++s) coef.back()[static_cast<std::size_t>(s)] = m.coef(r, s);
    }
    for (auto& row : coef) coef_rows.push_back(row.data());
    rho = m.rho;
    labels = m.labels;
    counts = m.sv_count;
    model.param.svm_type = C_SVC;
    model.param.kernel_type = m.kernel == trainer::KernelKind::Rbf ? RBF : LINEAR;
    model.param.gamma = m.gamma;
    model.nr_class = static_cast<int>(m.classes());
    model.l = n;
    model.SV = sv.data();
    model.sv_coef = coef_rows.data();
    model.rho = rho.data();
    model.label = labels.data();
    model.nSV = counts.data();
  }
};

// The trainer's path for one sequence: what the export check compares the runtime with.
struct DoublePath {
  const trainer::FitResult& fit;
  const LibsvmModel& svm;
  std::vector<const trainer::FittedChannel*> channels;
  double sink = 0;  // keeps the evaluated channels alive

  int run(const std::vector<formats::UserFrame>& frames) {
    const trainer::TrainedClassifier& k = *fit.classifier;
    trainer::FeatureExtractor extractor(k.feature_settings);
    trainer::ClassSwitch rule(k.switching, k.class_names.size(), k.idle_class);
    const std::size_t m = k.svm.classes();
    std::vector<double> values(m * (m - 1) / 2);
    std::vector<svm_node> x(k.svm.dims() + 1);
    int last = -1;
    for (const formats::UserFrame& f : frames) {
      const trainer::UserChannels u = trainer::user_channels(f);
      for (const trainer::FittedChannel* c : channels) {
        sink += trainer::evaluate(c->fit, u[static_cast<std::size_t>(c->user_channel)]);
      }
      const std::vector<double>& features = extractor.step(f);
      trainer::FrameDecision d;
      if (extractor.has_body()) {
        const Eigen::VectorXd in = k.svm_input(features);
        for (Eigen::Index i = 0; i < in.size(); ++i)
          x[static_cast<std::size_t>(i)] = {int(i) + 1, in[i]};
        x[static_cast<std::size_t>(in.size())] = {-1, 0};
        std::vector<double> dec(values.size());
        const int winner = static_cast<int>(svm_predict_values(&svm.model, x.data(), dec.data()));
        d = trainer::frame_decision(k.svm, k.class_names.size(), winner, dec);
      }
      last = rule.step(d);
    }
    return last;
  }
};

int steps_only(const std::string& model_path, const std::string& frames_path) {
  Runtime rt(formats::read_file(model_path));
  const formats::Recording r = formats::load_user_frames(frames_path);
  std::vector<puppet_user_frame> frames;
  for (const formats::UserFrame& f : r.frames) frames.push_back(test::recorded_frame(f));
  long long classes = 0;
  for (const puppet_user_frame& f : frames) classes += rt.step(f);
  std::printf("stepped %zu frames (%lld)\n", frames.size(), classes);
  return 0;
}

// Instructions inside puppet_step (and what it calls) per frame, by callgrind.
void callgrind(const std::string& dir, const std::string& model, const std::string& frames,
               std::size_t count) {
  if (std::system("valgrind --version > /dev/null 2>&1") != 0) {
    std::printf("instructions per frame: valgrind not found\n");
    return;
  }
  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) return;
  self[n] = 0;
  const std::string out = dir + "/callgrind.out";
  const std::string command =
      "valgrind --tool=callgrind --toggle-collect=puppet_step "
      "--callgrind-out-file=" +
      out + " " + self + " --steps " + model + " " + frames + " > " + dir + "/callgrind.log 2>&1";
  if (std::system(command.c_str()) != 0) {
    std::printf("instructions per frame: callgrind failed (%s/callgrind.log)\n", dir.c_str());
    return;
  }
  std::ifstream in(out);
  std::string line;
  unsigned long long total = 0;
  while (std::getline(in, line)) {
    if (line.rfind("summary:", 0) == 0 || line.rfind("totals:", 0) == 0) {
      total = std::stoull(line.substr(line.find(':') + 1));
    }
  }
  std::printf("instructions per frame: %.0f (callgrind, inside puppet_step, %zu frames)\n",
              static_cast<double>(total) / static_cast<double>(count), count);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--steps") return steps_only(argv[2], argv[3]);
  const std::string dir = test::scratch_dir("bench_runtime");
  const formats::Project project = formats::read_project(test::write_husky_project(dir).project);
  trainer::FitOptions options;
  options.evaluate = false;
  const trainer::FitResult fit = trainer::fit_project(project, options);
  const trainer::ExportResult r = trainer::build_model(fit, project);
  for (const std::string& line : trainer::describe_export(r)) std::printf("%s\n", line.c_str());

  // The frames: every labelled sequence at the model rate, rounded to whole mm.
  const std::vector<trainer::LabelledSequence> sequences =
      trainer::project_sequences(project, fit.data);
  std::vector<std::vector<formats::UserFrame>> rounded;
  formats::Recording all;
  all.joints = formats::kinect_v1();
  std::size_t count = 0;
  for (const trainer::LabelledSequence& s : sequences) {
    rounded.emplace_back();
    for (formats::UserFrame f : s.frames) {
      for (formats::Vec3& p : f.position_mm)
        p = {std::round(p.x), std::round(p.y), std::round(p.z)};
      rounded.back().push_back(f);
      f.time_s = static_cast<double>(count++) / 30;
      all.frames.push_back(f);
    }
  }
  const std::string model_path = dir + "/husky.puppet", frames_path = dir + "/frames.rec";
  formats::write_file_atomic(model_path, r.bytes.view());
  formats::save_user_frames(frames_path, all);

  Runtime rt(std::string(r.bytes.view()));
  std::vector<std::vector<puppet_user_frame>> inputs;
  for (const auto& s : rounded) {
    inputs.emplace_back();
    for (const formats::UserFrame& f : s) inputs.back().push_back(test::recorded_frame(f));
  }
  const LibsvmModel libsvm(fit.classifier->svm);
  DoublePath reference{fit, libsvm, {}};
  if (fit.regression) {
    for (const trainer::FittedChannel& c : fit.regression->channels) {
      if (c.fit.form != trainer::FitForm::None) reference.channels.push_back(&c);
    }
  }
  constexpr int kRounds = 5;
  long long sink = 0;
  auto t0 = Clock::now();
  for (int round = 0; round < kRounds; ++round) {
    for (const auto& s : inputs) {
      puppet_reset(rt.instance);
      for (const puppet_user_frame& f : s) sink += rt.step(f);
    }
  }
  const double runtime_s = std::chrono::duration<double>(Clock::now() - t0).count();
  t0 = Clock::now();
  for (int round = 0; round < kRounds; ++round) {
    for (const auto& s : rounded) sink += reference.run(s);
  }
  const double double_s = std::chrono::duration<double>(Clock::now() - t0).count();
  const double frames = static_cast<double>(count) * kRounds;
  std::printf(
      "time per frame: runtime %.2f us, trainer's double path + libsvm %.2f us: %.1fx "
      "(%zu frames x %d rounds; %lld)\n",
      1e6 * runtime_s / frames, 1e6 * double_s / frames, double_s / runtime_s, count, kRounds,
      sink + static_cast<long long>(reference.sink != 0));
  callgrind(dir, model_path, frames_path, count);
  std::printf(
      "goals: model <= 32768 bytes (%zu), workspace <= 4096 bytes (%zu), <= 150000 "
      "instructions per frame, >= 10x faster, class agreement >= 0.995 (%.4f), worst "
      "angle error <= 0.1 deg (%.6f)\n",
      r.bytes.size(), r.workspace_bytes, r.check.class_agreement(), r.check.worst_deg());
  return 0;
}
