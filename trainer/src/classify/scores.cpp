#include "classify/scores.h"

#include <stdexcept>

namespace puppet::trainer {

Confusion::Confusion(std::size_t classes)
    : classes_(classes), counts_(classes, std::vector<std::size_t>(classes + 1, 0)) {}

void Confusion::add(int truth, int predicted) {
  if (truth < 0) return;
  if (static_cast<std::size_t>(truth) >= classes_ ||
      (predicted >= 0 && static_cast<std::size_t>(predicted) >= classes_)) {
    throw std::out_of_range("confusion: class index out of range");
  }
  const std::size_t column = predicted < 0 ? classes_ : static_cast<std::size_t>(predicted);
  ++counts_[static_cast<std::size_t>(truth)][column];
}

void Confusion::merge(const Confusion& other) {
  if (other.classes_ != classes_) throw std::invalid_argument("confusion: class counts differ");
  for (std::size_t t = 0; t < classes_; ++t) {
    for (std::size_t p = 0; p <= classes_; ++p) counts_[t][p] += other.counts_[t][p];
  }
}

std::size_t Confusion::total() const {
  std::size_t n = 0;
  for (const auto& row : counts_) {
    for (std::size_t c : row) n += c;
  }
  return n;
}

std::size_t Confusion::right() const {
  std::size_t n = 0;
  for (std::size_t t = 0; t < classes_; ++t) n += counts_[t][t];
  return n;
}

double Confusion::accuracy() const {
  const std::size_t n = total();
  return n ? static_cast<double>(right()) / static_cast<double>(n) : 0;
}

double Confusion::recall(std::size_t truth) const {
  std::size_t n = 0;
  for (std::size_t c : counts_.at(truth)) n += c;
  return n ? static_cast<double>(counts_[truth][truth]) / static_cast<double>(n) : 0;
}

double Confusion::balanced_accuracy() const {
  double sum = 0;
  std::size_t present = 0;
  for (std::size_t t = 0; t < classes_; ++t) {
    std::size_t n = 0;
    for (std::size_t c : counts_[t]) n += c;
    if (n == 0) continue;
    sum += recall(t);
    ++present;
  }
  return present ? sum / static_cast<double>(present) : 0;
}

}  // namespace puppet::trainer
