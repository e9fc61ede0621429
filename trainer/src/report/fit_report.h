// The training report: report.json (every figure, for scripts) and report.html (the same
// figures for a person: the matching table, a plot per fitted channel of its data and
// curve, the classifier's cross-validated confusion matrix and accuracy). Both are written
// atomically into one directory.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "training/fit_project.h"

namespace puppet::trainer {

nlohmann::json report_json(const FitResult& fit);
std::string report_html(const FitResult& fit);

// Writes DIR/report.json and DIR/report.html (DIR is created when missing).
void write_report(const std::string& dir, const FitResult& fit);

}  // namespace puppet::trainer
