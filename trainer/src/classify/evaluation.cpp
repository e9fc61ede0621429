#include "classify/evaluation.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <set>
#include <stdexcept>

#include "classify/folds.h"
#include "classify/nearest_neighbour.h"

namespace puppet::trainer {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Where each (sequence, frame) sits in the table (frames without a body are absent).
using RowIndex = std::map<std::pair<int, std::size_t>, std::size_t>;

RowIndex index_rows(const FeatureTable& table) {
  RowIndex index;
  for (std::size_t r = 0; r < table.rows(); ++r) index[{table.sequence[r], table.frame[r]}] = r;
  return index;
}

std::vector<int> held_out_sequences(const FeatureTable& table,
                                    const std::vector<std::size_t>& test_rows) {
  std::set<int> seen;
  std::vector<int> out;
  for (std::size_t r : test_rows) {
    if (seen.insert(table.sequence[r]).second) out.push_back(table.sequence[r]);
  }
  return out;
}

// The shared bookkeeping of all methods: one held-out example's answers per frame.
struct Scorer {
  std::size_t classes;
  int idle_class;
  std::size_t window;

  void add(MethodScores& m, Confusion& fold_frames, Confusion& fold_clips,
           const LabelledSequence& seq, const std::vector<int>& predicted,
           const std::vector<std::size_t>& body_frames) const {
    // body_frames[f]: frames since the body began (0 without a body), features.h.
    std::vector<std::size_t> votes(classes, 0);
    for (std::size_t f = 0; f < seq.frames.size(); ++f) {
      const int truth = seq.label_at(f);
      if (truth < 0) continue;
      m.frames.add(truth, predicted[f]);
      fold_frames.add(truth, predicted[f]);
      if (body_frames[f] > window) m.frames_after_window.add(truth, predicted[f]);
      const bool counts =
          predicted[f] >= 0 && (predicted[f] != idle_class || seq.label == idle_class);
      if (counts) ++votes[static_cast<std::size_t>(predicted[f])];
    }
    int vote = -1;
    for (std::size_t c = 0; c < classes; ++c) {
      if (votes[c] > 0 && (vote < 0 || votes[c] > votes[static_cast<std::size_t>(vote)]))
        vote = static_cast<int>(c);
    }
    m.clips.add(seq.label, vote);
    fold_clips.add(seq.label, vote);
  }
};

MethodScores empty_scores(const std::string& name, std::size_t classes) {
  MethodScores m;
  m.method = name;
  m.frames = m.frames_after_window = m.clips = m.switched = Confusion(classes);
  return m;
}

struct Context {
  const std::vector<LabelledSequence>& sequences;
  const FeatureTable& table;
  const Folds& folds;
  const RowIndex& rows;
  std::vector<std::vector<std::size_t>> body_frames;  // per sequence, per frame (0: no body)
  Scorer scorer;
};

std::string svm_name(const ClassifierSettings& s) {
  const std::string kernel = s.kernel == KernelKind::Rbf ? "RBF SVM" : "linear SVM";
  return kernel + " (" + describe_budget(s.budget) + ")";
}

MethodScores run_svm(const Context& ctx, const std::vector<std::string>& names,
                     const ClassifierSettings& settings, const std::string& stage,
                     const ProgressFn& progress, std::vector<SwitchingRule>* rules) {
  MethodScores m = empty_scores(svm_name(settings), names.size());
  double sv = 0, dims = 0, bytes = 0;
  for (std::size_t f = 0; f < ctx.folds.size(); ++f) {
    report(progress, stage, f, ctx.folds.size());
    const auto start = Clock::now();
    const FeatureTable train = select_rows(ctx.table, ctx.folds.train[f]);
    const TrainedClassifier clf = train_classifier_on_table(train, names, settings);
    m.train_seconds += seconds_since(start);
    sv += static_cast<double>(clf.cost.support_vectors);
    dims += static_cast<double>(clf.cost.dims);
    bytes += static_cast<double>(clf.cost.bytes);
    m.max_bytes = std::max(m.max_bytes, clf.cost.bytes);
    if (rules) rules->push_back(clf.switching);
    Confusion fold_frames(names.size()), fold_clips(names.size());
    for (int s : held_out_sequences(ctx.table, ctx.folds.test[f])) {
      const LabelledSequence& seq = ctx.sequences[static_cast<std::size_t>(s)];
      std::vector<int> predicted(seq.frames.size(), -1);
      ClassSwitch switcher(clf.switching, names.size(), settings.idle_class);
      for (std::size_t i = 0; i < seq.frames.size(); ++i) {
        FrameDecision d;
        auto it = ctx.rows.find({s, i});
        if (it != ctx.rows.end()) {
          const Eigen::VectorXd raw =
              ctx.table.x.row(static_cast<Eigen::Index>(it->second)).transpose();
          d = clf.decide(std::vector<double>(raw.data(), raw.data() + raw.size()));
          predicted[i] = d.winner;
        }
        const int before = switcher.current();
        const int now = switcher.step(d);
        m.switched.add(seq.label_at(i), now);
        if (now != before) {
          ++m.switches;
          const bool standing = settings.idle_class >= 0 && seq.label_at(i) == settings.idle_class;
          if (standing && now != settings.idle_class) ++m.idle_false_starts;
        }
      }
      ctx.scorer.add(m, fold_frames, fold_clips, seq, predicted,
                     ctx.body_frames[static_cast<std::size_t>(s)]);
    }
    m.fold_frame_accuracy.push_back(fold_frames.accuracy());
    m.fold_clip_accuracy.push_back(fold_clips.accuracy());
  }
  report(progress, stage, ctx.folds.size(), ctx.folds.size());
  const auto n = static_cast<double>(ctx.folds.size());
  m.mean_support_vectors = sv / n;
  m.mean_dims = dims / n;
  m.mean_bytes = bytes / n;
  return m;
}

Eigen::MatrixXd table_rows(const FeatureTable& t, const std::vector<std::size_t>& rows) {
  return select_rows(t, rows).x;
}

MethodScores run_nearest_neighbour(const Context& ctx, std::size_t classes,
                                   const ProgressFn& progress) {
  MethodScores m = empty_scores("1-nearest neighbour (unbudgeted)", classes);
  double stored = 0;
  for (std::size_t f = 0; f < ctx.folds.size(); ++f) {
    report(progress, "1-nearest neighbour", f, ctx.folds.size());
    const auto start = Clock::now();
    const FeatureTable train = select_rows(ctx.table, ctx.folds.train[f]);
    const FeatureScaling scaling = fit_scaling(train.x);
    const Eigen::MatrixXd train_x = scaling.apply_rows(train.x);
    m.train_seconds += seconds_since(start);
    stored += static_cast<double>(train_x.rows());
    const std::size_t bytes = static_cast<std::size_t>(train_x.size()) * 2;
    m.max_bytes = std::max(m.max_bytes, bytes);
    m.mean_bytes += static_cast<double>(bytes);
    Confusion fold_frames(classes), fold_clips(classes);
    for (int s : held_out_sequences(ctx.table, ctx.folds.test[f])) {
      const LabelledSequence& seq = ctx.sequences[static_cast<std::size_t>(s)];
      std::vector<std::size_t> rows;
      std::vector<std::size_t> frames;
      for (std::size_t i = 0; i < seq.frames.size(); ++i) {
        auto it = ctx.rows.find({s, i});
        if (it == ctx.rows.end()) continue;
        rows.push_back(it->second);
        frames.push_back(i);
      }
      std::vector<int> predicted(seq.frames.size(), -1);
      if (!rows.empty()) {
        const std::vector<int> answer = nearest_neighbour_labels(
            train_x, train.label, scaling.apply_rows(table_rows(ctx.table, rows)));
        for (std::size_t i = 0; i < frames.size(); ++i) predicted[frames[i]] = answer[i];
      }
      ctx.scorer.add(m, fold_frames, fold_clips, seq, predicted,
                     ctx.body_frames[static_cast<std::size_t>(s)]);
    }
    m.fold_frame_accuracy.push_back(fold_frames.accuracy());
    m.fold_clip_accuracy.push_back(fold_clips.accuracy());
  }
  const auto n = static_cast<double>(ctx.folds.size());
  m.mean_support_vectors = stored / n;  // every stored row plays the part of a support vector
  m.mean_dims = static_cast<double>(ctx.table.x.cols());
  m.mean_bytes /= n;
  return m;
}

}  // namespace

std::vector<formats::ClassifierBudget> default_budget_table() {
  std::vector<formats::ClassifierBudget> out;
  for (std::uint64_t kib : {4, 8, 16, 32, 0}) {
    formats::ClassifierBudget b;
    b.kind =
        kib ? formats::ClassifierBudget::Kind::Bytes : formats::ClassifierBudget::Kind::Unlimited;
    b.limit = kib * 1024;
    out.push_back(b);
  }
  return out;
}

Evaluation leave_subjects_out(const std::vector<LabelledSequence>& sequences,
                              const std::vector<std::string>& class_names,
                              const EvaluationSettings& settings, const ProgressFn& progress) {
  const ClassifierSettings& cs = settings.classifier;
  report(progress, "features", 0, 1);
  const FeatureTable table = build_feature_table(sequences, cs.features);
  if (table.subjects.size() < 2) {
    throw std::invalid_argument(
        "leave-subjects-out evaluation needs examples of two subjects at least");
  }
  const Folds folds = make_folds(table, formats::CrossValidation::BySubject,
                                 std::min(settings.max_folds, table.subjects.size()), cs.seed);
  report(progress, "features", 1, 1);

  Evaluation ev;
  ev.class_names = class_names;
  ev.idle_class = cs.idle_class;
  ev.window_frames = FeatureExtractor(cs.features).window();
  for (std::size_t f = 0; f < folds.size(); ++f) {
    std::vector<std::string> who;
    for (std::size_t r : folds.test[f]) {
      const std::string& s = table.subjects[static_cast<std::size_t>(table.subject[r])];
      if (std::find(who.begin(), who.end(), s) == who.end()) who.push_back(s);
    }
    ev.fold_subjects.push_back(who);
  }
  const RowIndex rows = index_rows(table);
  Context ctx{sequences, table, folds,
              rows,      {},    Scorer{class_names.size(), cs.idle_class, ev.window_frames}};
  for (const LabelledSequence& seq : sequences) ctx.body_frames.emplace_back(seq.frames.size(), 0);
  for (std::size_t r = 0; r < table.rows(); ++r) {
    ctx.body_frames[static_cast<std::size_t>(table.sequence[r])][table.frame[r]] =
        table.body_frames[r];
  }
  ev.classifier = run_svm(ctx, class_names, cs, "evaluation", progress, &ev.fold_switching);
  if (settings.baselines) {
    ev.baselines.push_back(run_nearest_neighbour(ctx, class_names.size(), progress));
    ClassifierSettings linear = cs;
    linear.kernel = KernelKind::Linear;
    linear.reduction = ReductionKind::None;
    linear.budget.kind = formats::ClassifierBudget::Kind::Unlimited;
    linear.dims.reset();
    linear.gamma.reset();
    ev.baselines.push_back(run_svm(ctx, class_names, linear, "linear SVM", progress, nullptr));
    ev.baselines.back().method = "linear SVM (unbudgeted)";
  }
  for (const formats::ClassifierBudget& b : settings.budgets) {
    ClassifierSettings s = cs;
    s.budget = b;
    BudgetRow row{b, "", empty_scores(svm_name(s), class_names.size())};
    try {
      row.scores = run_svm(ctx, class_names, s, "budget " + describe_budget(b), progress, nullptr);
    } catch (const std::invalid_argument& e) {
      row.error = e.what();  // a budget too small for any model: the table says so
    }
    ev.budget_table.push_back(std::move(row));
  }
  return ev;
}

}  // namespace puppet::trainer
