#include "classify/training_set.h"

#include <map>
#include <stdexcept>

namespace puppet::trainer {

FeatureTable build_feature_table(const std::vector<LabelledSequence>& sequences,
                                 const FeatureSettings& settings) {
  FeatureTable table;
  std::map<std::string, int> subject_index;
  std::vector<std::vector<double>> rows;
  for (std::size_t s = 0; s < sequences.size(); ++s) {
    const LabelledSequence& seq = sequences[s];
    if (!seq.frame_labels.empty() && seq.frame_labels.size() != seq.frames.size()) {
      throw std::invalid_argument("training set: " + seq.source + " has " +
                                  std::to_string(seq.frame_labels.size()) + " frame labels for " +
                                  std::to_string(seq.frames.size()) + " frames");
    }
    auto [it, fresh] = subject_index.emplace(seq.subject, static_cast<int>(table.subjects.size()));
    if (fresh) table.subjects.push_back(seq.subject);
    const SequenceFeatures f = extract_features(seq.frames, settings);
    for (std::size_t i = 0; i < seq.frames.size(); ++i) {
      const int label = seq.label_at(i);
      if (label < 0 || !f.has_body[i]) continue;
      rows.push_back(f.rows[i]);
      table.label.push_back(label);
      table.sequence.push_back(static_cast<int>(s));
      table.frame.push_back(i);
      table.body_frames.push_back(f.body_frames[i]);
      table.subject.push_back(it->second);
      table.origin.push_back(seq.origin >= 0 ? seq.origin : static_cast<int>(s));
    }
  }
  const std::size_t cols = FeatureExtractor(settings).feature_count();
  table.x.resize(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(cols));
  for (std::size_t r = 0; r < rows.size(); ++r) {
    for (std::size_t c = 0; c < cols; ++c) {
      table.x(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = rows[r][c];
    }
  }
  return table;
}

FeatureTable select_rows(const FeatureTable& table, const std::vector<std::size_t>& keep) {
  FeatureTable out;
  std::map<int, int> subject_index;  // old index -> new, in order of appearance
  out.x.resize(static_cast<Eigen::Index>(keep.size()), table.x.cols());
  // Column by column, the storage order (a row copy strides across the whole table).
  for (Eigen::Index c = 0; c < table.x.cols(); ++c) {
    for (std::size_t i = 0; i < keep.size(); ++i) {
      out.x(static_cast<Eigen::Index>(i), c) = table.x(static_cast<Eigen::Index>(keep[i]), c);
    }
  }
  for (std::size_t i = 0; i < keep.size(); ++i) {
    const std::size_t r = keep[i];
    out.label.push_back(table.label[r]);
    out.sequence.push_back(table.sequence[r]);
    out.frame.push_back(table.frame[r]);
    out.body_frames.push_back(table.body_frames[r]);
    out.origin.push_back(table.origin[r]);
    auto [it, fresh] =
        subject_index.emplace(table.subject[r], static_cast<int>(out.subjects.size()));
    if (fresh) out.subjects.push_back(table.subjects[static_cast<std::size_t>(table.subject[r])]);
    out.subject.push_back(it->second);
  }
  return out;
}

}  // namespace puppet::trainer
