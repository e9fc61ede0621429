#include "classify/model_cost.h"

#include <limits>

namespace puppet::trainer {

namespace {

constexpr std::size_t kHeaderBytes = 16;
constexpr std::size_t kTrailerBytes = 8;  // gamma (int32), switch frames and margin (int16)

std::size_t fixed_bytes(ReductionKind reduction, std::size_t input_dims, std::size_t dims,
                        std::size_t classes) {
  const std::size_t scaled = reduction == ReductionKind::Selection ? dims : input_dims;
  std::size_t bytes =
      kHeaderBytes + 4 * scaled + 4 * classes + 2 * classes * (classes - 1) + kTrailerBytes;
  if (reduction == ReductionKind::Selection) bytes += 2 * dims;
  if (reduction == ReductionKind::Pca) bytes += 2 * dims * input_dims + 2 * dims;
  return bytes;
}

std::size_t bytes_per_vector(std::size_t dims, std::size_t classes) {
  return 2 * dims + 2 * (classes - 1);
}

}  // namespace

std::size_t model_section_bytes(ReductionKind reduction, std::size_t input_dims, std::size_t dims,
                                std::size_t support_vectors, std::size_t classes) {
  if (classes == 0) classes = 1;
  return fixed_bytes(reduction, input_dims, dims, classes) +
         support_vectors * bytes_per_vector(dims, classes);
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
  c.workspace_bytes = 4 * support_vectors + 2 * scaled + 2 * dims +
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
      return static_cast<std::size_t>((budget.limit - fixed) / bytes_per_vector(dims, classes));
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
