#include "classify/model_cost.h"

#include <limits>

namespace puppet::trainer {

namespace {

// The records of runtime/src/jobs: ClassifierHeader (24), FeatureParams (20) and
// SwitchParams (8); quantise_classifier.h fills them and its test checks these sizes.
constexpr std::size_t kFixedRecordBytes = 24 + 20 + 8;

// int16 tables are padded to 4 bytes, so every table starts 4-byte aligned.
std::size_t int16_table(std::size_t values) {
  return (2 * values + 3) / 4 * 4;
}

std::size_t fixed_bytes(ReductionKind reduction, std::size_t input_dims, std::size_t dims,
                        std::size_t classes) {
  const std::size_t scaled = reduction == ReductionKind::Selection ? dims : input_dims;
  // factors (int32 per scaled feature), offsets (int32 per dimension), class table, rho.
  std::size_t bytes =
      kFixedRecordBytes + 4 * scaled + 4 * dims + 4 * classes + 2 * classes * (classes - 1);
  if (reduction == ReductionKind::Selection) bytes += int16_table(dims);
  if (reduction == ReductionKind::Pca) bytes += int16_table(dims * input_dims);
  return bytes;
}

std::size_t vector_bytes(std::size_t support_vectors, std::size_t dims, std::size_t classes) {
  return int16_table(support_vectors * dims) + int16_table(support_vectors * (classes - 1));
}

std::size_t bytes_per_vector(std::size_t dims, std::size_t classes) {
  return 2 * dims + 2 * (classes - 1);
}

}  // namespace

std::size_t model_section_bytes(ReductionKind reduction, std::size_t input_dims, std::size_t dims,
                                std::size_t support_vectors, std::size_t classes) {
  if (classes == 0) classes = 1;
  return fixed_bytes(reduction, input_dims, dims, classes) +
         vector_bytes(support_vectors, dims, classes);
}

ClassifierCost classifier_cost(ReductionKind reduction, std::size_t input_dims, std::size_t dims,
                               std::size_t support_vectors, std::size_t classes) {
  ClassifierCost c;
  c.reduction = reduction;
  c.input_dims = input_dims;
  c.dims = dims;
  c.support_vectors = support_vectors;
  c.classes = classes;
  c.bytes = model_section_bytes(reduction, input_dims, dims, support_vectors, classes);
  c.multiply_adds = support_vectors * dims + support_vectors * (classes > 0 ? classes - 1 : 0) +
                    (reduction == ReductionKind::Pca ? dims * input_dims : 0);
  const std::size_t scaled = reduction == ReductionKind::Selection ? dims : input_dims;
  c.workspace_bytes = 4 * support_vectors + 4 * scaled + 4 * dims +
                      2 * classes * (classes > 0 ? classes - 1 : 0) + 2 * classes;
  return c;
}

bool within_budget(const ClassifierCost& cost, const formats::ClassifierBudget& budget) {
  switch (budget.kind) {
    case formats::ClassifierBudget::Kind::None:
    case formats::ClassifierBudget::Kind::Unlimited:
      return true;
    case formats::ClassifierBudget::Kind::VectorDims:
      return cost.vector_dims() <= budget.limit;
    case formats::ClassifierBudget::Kind::Bytes:
      return cost.bytes <= budget.limit;
  }
  return false;
}

std::size_t max_support_vectors(const formats::ClassifierBudget& budget, ReductionKind reduction,
                                std::size_t input_dims, std::size_t dims, std::size_t classes) {
  if (classes == 0) classes = 1;
  switch (budget.kind) {
    case formats::ClassifierBudget::Kind::None:
    case formats::ClassifierBudget::Kind::Unlimited:
      return std::numeric_limits<std::size_t>::max();
    case formats::ClassifierBudget::Kind::VectorDims:
      return dims == 0 ? std::numeric_limits<std::size_t>::max()
                       : static_cast<std::size_t>(budget.limit / dims);
    case formats::ClassifierBudget::Kind::Bytes: {
      const std::size_t fixed = fixed_bytes(reduction, input_dims, dims, classes);
      if (budget.limit < fixed) return 0;
      // The linear count, less one when the tables' padding takes the last bytes.
      auto n = static_cast<std::size_t>((budget.limit - fixed) / bytes_per_vector(dims, classes));
      while (n > 0 && fixed + vector_bytes(n, dims, classes) > budget.limit) --n;
      return n;
    }
  }
  return 0;
}

formats::ClassifierBudget default_classifier_budget() {
  formats::ClassifierBudget b;
  b.kind = formats::ClassifierBudget::Kind::Bytes;
  b.limit = 16384;
  return b;
}

std::string describe_budget(const formats::ClassifierBudget& budget) {
  switch (budget.kind) {
    case formats::ClassifierBudget::Kind::None:
    case formats::ClassifierBudget::Kind::Unlimited:
      return "unbudgeted";
    case formats::ClassifierBudget::Kind::VectorDims:
      return "support_vectors*dims <= " + std::to_string(budget.limit);
    case formats::ClassifierBudget::Kind::Bytes:
      return std::to_string(budget.limit) + " bytes";
  }
  return "?";
}

}  // namespace puppet::trainer
