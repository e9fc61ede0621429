// Counting right and wrong answers: a confusion matrix over class indices, with a column
// for "no answer" (a frame before any body, or an abstention).
#pragma once

#include <cstddef>
#include <vector>

namespace puppet::trainer {

class Confusion {
 public:
  explicit Confusion(std::size_t classes = 0);

  // predicted < 0: no answer (counted, never right). truth < 0 is not counted.
  void add(int truth, int predicted);
  void merge(const Confusion& other);

  std::size_t classes() const { return classes_; }
  // counts[truth][predicted]; predicted == classes() is "no answer".
  const std::vector<std::vector<std::size_t>>& counts() const { return counts_; }
  std::size_t total() const;
  std::size_t right() const;
  double accuracy() const;  // right / total (0 when empty)
  // Mean over classes that occur in the truth of their recall.
  double balanced_accuracy() const;
  double recall(std::size_t truth) const;

 private:
  std::size_t classes_;
  std::vector<std::vector<std::size_t>> counts_;
};

}  // namespace puppet::trainer
