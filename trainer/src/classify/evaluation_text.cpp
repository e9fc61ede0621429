#include "classify/evaluation_text.h"

#include <algorithm>
#include <cstdio>

namespace puppet::trainer {

namespace {

std::string format(const char* pattern, double a) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, pattern, a);
  return buffer;
}

std::string padded(const std::string& text, std::size_t width) {
  return text.size() >= width ? text : text + std::string(width - text.size(), ' ');
}

std::string method_line(const MethodScores& m) {
  std::string line = padded(m.method, 34);
  line += format("%10.3f", m.frame_accuracy());
  line += format("%12.3f", m.frame_accuracy_after_window());
  line += format("%10.3f", m.clip_accuracy());
  line +=
      m.switched.total() ? format("%10.3f", m.switched.accuracy()) : std::string(10 - 1, ' ') + "-";
  line += format("%8.0f", m.mean_support_vectors) + " x" + format("%4.0f", m.mean_dims);
  line += format("%11.0f", m.max_bytes);
  line += format("%9.1f", m.train_seconds) + "\n";
  return line;
}

std::string header() {
  return padded("method", 34) +
         "  frames  after window     clips  switched   SVs x dims   bytes  train s\n";
}

}  // namespace

std::string method_table(const Evaluation& ev) {
  std::string out = header() + method_line(ev.classifier);
  for (const MethodScores& b : ev.baselines) out += method_line(b);
  return out;
}

std::string budget_table_text(const Evaluation& ev) {
  if (ev.budget_table.empty()) return "";
  std::string out = header();
  for (const BudgetRow& row : ev.budget_table) {
    if (!row.error.empty()) {
      out += padded(row.scores.method, 34) + "  " + row.error + "\n";
      continue;
    }
    out += method_line(row.scores);
  }
  return out;
}

std::string confusion_text(const Confusion& confusion, const std::vector<std::string>& names) {
  std::size_t width = 6;
  for (const std::string& n : names) width = std::max(width, n.size() + 2);
  std::string out = padded("true \\ answered", width);
  for (std::size_t c = 0; c < names.size(); ++c) out += format("%6.0f", static_cast<double>(c));
  out += "     -\n";
  for (std::size_t t = 0; t < confusion.classes(); ++t) {
    out += padded(std::to_string(t) + " " + names[t], width);
    for (std::size_t c : confusion.counts()[t]) out += format("%6.0f", static_cast<double>(c));
    out += "\n";
  }
  return out;
}

std::string evaluation_text(const Evaluation& ev) {
  const bool lso = ev.held_out.empty() || ev.held_out == "leave-subjects-out";
  std::string out =
      lso ? "leave-subjects-out, " + std::to_string(ev.fold_subjects.size()) + " folds (held out:"
          : "held-out " + ev.held_out + ", trained on every example (subjects:";
  for (const auto& who : ev.fold_subjects) {
    out += " [";
    for (std::size_t i = 0; i < who.size(); ++i) out += (i ? " " : "") + who[i];
    out += "]";
  }
  out += "); 'after window' = frames after the first " + std::to_string(ev.window_frames) + "\n";
  out += method_table(ev);
  if (!ev.budget_table.empty()) out += "\naccuracy against cost:\n" + budget_table_text(ev);
  if (ev.idle_class >= 0) {
    out += "switches of the switched output: " + std::to_string(ev.classifier.switches) +
           ", of them to an action while standing: " +
           std::to_string(ev.classifier.idle_false_starts) + "\n";
  }
  out += "\nconfusion (" + ev.classifier.method + ", frames):\n" +
         confusion_text(ev.classifier.frames, ev.class_names);
  return out;
}

}  // namespace puppet::trainer
