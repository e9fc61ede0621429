// The evaluation as plain text, for `puppet-train eval` on a terminal and for the bench:
// one line per method (per frame, per frame after the window, per clip, model size), the
// budget table, and the classifier's confusion matrix.
#pragma once

#include <string>

#include "classify/evaluation.h"

namespace puppet::trainer {

std::string method_table(const Evaluation& evaluation);
std::string budget_table_text(const Evaluation& evaluation);
// Rows: true class; columns: answered class, then "-" (no answer). Per-frame counts.
std::string confusion_text(const Confusion& confusion, const std::vector<std::string>& class_names);
std::string evaluation_text(const Evaluation& evaluation);

}  // namespace puppet::trainer
