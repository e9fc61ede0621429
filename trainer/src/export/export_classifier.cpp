// The classifier section (models/FORMAT.md, section 12): the trained classifier quantised by
// the classifier's own rules (classify/quantise_classifier.h) and laid out as the runtime
// reads it (runtime/src/model/classifier_layout.h).
#include <cstring>
#include <stdexcept>

#include "classify/quantise_classifier.h"
#include "export/model_contents.h"
#include "model/classifier_layout.h"

namespace puppet::trainer {
namespace {

template <typename T>
void put(std::vector<std::uint8_t>& out, std::uint64_t offset, const std::vector<T>& values) {
  if (!values.empty()) std::memcpy(out.data() + offset, values.data(), values.size() * sizeof(T));
}

template <typename T>
void put_record(std::vector<std::uint8_t>& out, std::uint64_t offset, const T& record) {
  std::memcpy(out.data() + offset, &record, sizeof record);
}

}  // namespace

void add_classifier(const FitResult& fit, ModelContents& out) {
  if (!fit.classifier) return;
  const QuantisedClassifier q = quantise_classifier(*fit.classifier);
  const rt::model::ClassifierLayout l = rt::model::classifier_layout(q.header);
  if (l.total != q.section_bytes()) {
    throw std::logic_error("the classifier's layout and its quantised size disagree");
  }
  out.classifier.assign(static_cast<std::size_t>(l.total), 0);  // padding stays 0
  put_record(out.classifier, l.features, q.features);
  put_record(out.classifier, l.switching, q.switching);
  put_record(out.classifier, l.header, q.header);
  put(out.classifier, l.factors, q.factors);
  put(out.classifier, l.selection, q.selection);
  put(out.classifier, l.matrix, q.matrix);
  put(out.classifier, l.offsets, q.offsets);
  put(out.classifier, l.classes, q.classes);
  put(out.classifier, l.support_vectors, q.support_vectors);
  put(out.classifier, l.coefficients, q.coefficients);
  put(out.classifier, l.rho, q.rho);
  if (q.limited_factors > 0) {
    out.notes.push_back("classifier: " + std::to_string(q.limited_factors) +
                        " features of a very narrow training range are scaled less than "
                        "svm-scale would (classify_job.h)");
  }
}

}  // namespace puppet::trainer
