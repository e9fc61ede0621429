// The classifier's cost: the size of its model section as the runtime stores it, and the
// work per frame. The records and tables are those of runtime/src/jobs (features_job.h,
// classify_job.h, switch_job.h; quantise_classifier.h fills them); docs/classifier.md "Cost"
// gives the layout. With k classes, n support vectors, s scaled features (input_dims for PCA
// and none, dims for selection), int16 tables padded to a multiple of 4 bytes (pad4):
//
//   header, feature params, switching rule     24 + 20 + 8 bytes
//   scale factors   int32 per scaled feature   4 * s
//   reduction       selection: uint16 indices  pad4(2 * dims)
//                   pca: int16 matrix          pad4(2 * dims * input_dims)
//   offsets         int32 per dimension        4 * dims (svm-scale's offsets folded in)
//   class table     label and nSV, uint16 each 4 * k
//   support vectors int16                      pad4(2 * n * dims)
//   coefficients    int16, (k - 1) per vector  pad4(2 * n * (k - 1))
//   rho             int32 per class pair       4 * k (k - 1) / 2
//
// Per frame the kernel costs n * dims multiply-adds and n exponentials, the coefficients
// n * (k - 1), the reduction dims * input_dims (pca).
//
// The runtime's workspace for the decision (besides the features' own state, features.h):
//   kernel values 4 * n, scaled features 4 * s, SVM input 4 * dims (int32 each),
//   decision values (int32) 4 * k (k - 1) / 2, votes (uint16) 2 * k.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "classify/dimension_reduction.h"
#include "project/project.h"

namespace puppet::trainer {

struct ClassifierCost {
  ReductionKind reduction = ReductionKind::None;
  std::size_t input_dims = 0;  // features the extractor computes
  std::size_t dims = 0;        // dimensions the SVM sees
  std::size_t support_vectors = 0;
  std::size_t classes = 0;
  std::size_t bytes = 0;            // model_section_bytes
  std::size_t multiply_adds = 0;    // per frame: reduction + kernel + coefficients
  std::size_t workspace_bytes = 0;  // the runtime's scratch for one decision

  std::uint64_t vector_dims() const { return std::uint64_t{support_vectors} * dims; }
};

std::size_t model_section_bytes(ReductionKind reduction, std::size_t input_dims, std::size_t dims,
                                std::size_t support_vectors, std::size_t classes);
ClassifierCost classifier_cost(ReductionKind reduction, std::size_t input_dims, std::size_t dims,
                               std::size_t support_vectors, std::size_t classes);

bool within_budget(const ClassifierCost& cost, const formats::ClassifierBudget& budget);
// The most support vectors a model of this shape may keep under the budget (SIZE_MAX when
// unbudgeted: Kind::None or Kind::Unlimited; 0 when even none fit). The classifier settings
// replace a project's Kind::None ("not given") by default_classifier_budget().
std::size_t max_support_vectors(const formats::ClassifierBudget& budget, ReductionKind reduction,
                                std::size_t input_dims, std::size_t dims, std::size_t classes);

// The default budget: 16 KiB for the classifier section, half of the 32 KB model goal for a
// small board, leaving the rest to clips, regressions and skeletons.
formats::ClassifierBudget default_classifier_budget();
std::string describe_budget(const formats::ClassifierBudget& budget);

}  // namespace puppet::trainer
