// The real Kinect data as the classifier's tests and bench use it: MSR Action3D clips (one
// example each, class from the file name) and UTKinect segments (with up to two seconds of
// the recording before each as unlabelled warm-up), resampled to the model rate. Subjects are
// qualified by dataset ("msr-action3d:1"): the two datasets number different people alike.
#pragma once

#include <string>
#include <vector>

#include "classify/training_set.h"

namespace puppet::test {

struct RealDataSet {
  std::vector<std::string> class_names;
  std::vector<trainer::LabelledSequence> sequences;
};

// Every *_skeleton3D.txt in `dir`, sorted by name; classes in order of first appearance.
RealDataSet load_msr_action3d(const std::string& dir);
// Every joints_*.txt in `dir` (actionLabel.txt next to them); classes appended to `into`'s.
void add_utkinect(const std::string& dir, RealDataSet& into);

// The findings' baselines (classifier-findings.md, measured there on the same MSR files):
// per frame, per frame after the first window, per clip. Quoted for printing beside ours.
struct QuotedBaseline {
  const char* method;
  double frame, after_window, clip;  // negative: not given
};
const std::vector<QuotedBaseline>& findings_baselines();

}  // namespace puppet::test
