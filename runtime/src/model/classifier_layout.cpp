#include "model/classifier_layout.h"

namespace puppet::rt::model {
namespace {

uint64_t padded(uint64_t bytes) {
  return (bytes + 3) & ~uint64_t{3};
}

}  // namespace

ClassifierLayout classifier_layout(const ClassifierHeader& h) {
  const uint64_t dims = h.dims, k = h.classes, n = h.support_vectors;
  const bool pca = h.reduction == static_cast<uint8_t>(ReductionKind::Pca);
  const bool selected = h.reduction == static_cast<uint8_t>(ReductionKind::Selection);
  ClassifierLayout l;
  l.features = 0;
  l.switching = l.features + sizeof(FeatureParams);
  l.header = l.switching + sizeof(SwitchParams);
  l.factors = l.header + sizeof(ClassifierHeader);
  l.selection = l.factors + 4 * uint64_t{h.scaled_dims};
  l.matrix = l.selection + padded(selected ? 2 * dims : 0);
  l.offsets = l.matrix + padded(pca ? 2 * dims * h.input_dims : 0);
  l.classes = l.offsets + 4 * dims;
  l.support_vectors = l.classes + sizeof(rt::ClassRecord) * k;
  l.coefficients = l.support_vectors + padded(2 * n * dims);
  l.rho = l.coefficients + padded(2 * (k > 0 ? k - 1 : 0) * n);
  l.total = l.rho + 4 * uint64_t{class_pairs(h.classes)};
  return l;
}

}  // namespace puppet::rt::model
