#include "classify/thin_project.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include "classify/body_normaliser.h"

namespace puppet::trainer {

namespace {

std::string percent(double share) {
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "%.0f %%", 100 * share);
  return buffer;
}

// Where the two classes' mean poses differ most: the bone whose mean direction over the
// window (the features' `mean` block) is furthest apart between them, and by how much.
std::string pose_difference(const FeatureTable& table, int a, int b) {
  const Eigen::Index first = 3 * static_cast<Eigen::Index>(kPoseBones);  // the mean block
  Eigen::VectorXd ma = Eigen::VectorXd::Zero(first), mb = Eigen::VectorXd::Zero(first);
  double na = 0, nb = 0;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    if (table.label[r] != a && table.label[r] != b) continue;
    const Eigen::VectorXd v =
        table.x.row(static_cast<Eigen::Index>(r)).segment(first, first).transpose();
    if (table.label[r] == a) {
      ma += v, na += 1;
    } else {
      mb += v, nb += 1;
    }
  }
  if (na == 0 || nb == 0) return "";
  ma /= na;
  mb /= nb;
  double worst = -1;
  std::size_t bone = 0;
  for (std::size_t i = 0; i < kPoseBones; ++i) {
    const Eigen::Vector3d u = ma.segment<3>(static_cast<Eigen::Index>(3 * i));
    const Eigen::Vector3d w = mb.segment<3>(static_cast<Eigen::Index>(3 * i));
    if (u.norm() < 1e-9 || w.norm() < 1e-9) continue;
    const double angle = std::acos(std::clamp(u.dot(w) / (u.norm() * w.norm()), -1.0, 1.0)) * 180 /
                         3.14159265358979323846;
    if (angle > worst) worst = angle, bone = i;
  }
  if (worst < 0) return "";
  char buffer[160];
  std::snprintf(buffer, sizeof buffer,
                "the largest difference of their mean poses is the %s's direction, %.0f degrees",
                pose_bone_names()[bone], worst);
  return buffer;
}

}  // namespace

std::vector<std::string> thin_project_warnings(const FeatureTable& table,
                                               const std::vector<std::string>& names,
                                               int idle_class, const Confusion* cv,
                                               const ThinSettings& settings) {
  std::vector<std::string> out;
  std::vector<std::set<int>> examples(names.size());
  std::vector<std::set<std::string>> subjects(names.size());
  for (std::size_t r = 0; r < table.rows(); ++r) {
    if (table.augmented(r)) continue;
    const auto c = static_cast<std::size_t>(table.label[r]);
    if (c >= names.size()) continue;
    examples[c].insert(table.origin[r]);
    subjects[c].insert(table.subjects[static_cast<std::size_t>(table.subject[r])]);
  }
  for (std::size_t c = 0; c < names.size(); ++c) {
    if (static_cast<int>(c) == idle_class) continue;
    const std::size_t n = examples[c].size();
    if (n < settings.min_examples) {
      out.push_back("class '" + names[c] + "' has " + std::to_string(n) + " example" +
                    (n == 1 ? "" : "s") + ": give it " + std::to_string(settings.min_examples) +
                    " or more, of more than one person");
    }
    if (n >= 2 && subjects[c].size() == 1) {
      const std::string who = *subjects[c].begin();
      out.push_back("class '" + names[c] + "': all " + std::to_string(n) + " examples are " +
                    (who.empty() ? "one unnamed person's" : who + "'s") +
                    ": the model learns how one person does it; add examples of others");
    }
  }
  if (!cv) return out;
  // A class cross-validation could hold out whole (one example, or one person's when folds
  // go by subject) says nothing about telling classes apart: the warnings above cover it.
  std::vector<bool> testable(names.size());
  for (std::size_t c = 0; c < names.size(); ++c) {
    testable[c] =
        examples[c].size() >= 2 &&
        (subjects[c].size() >= 2 || (subjects[c].size() == 1 && subjects[c].begin()->empty()));
  }
  // Standing frames inside an action are the idle class's to share: pairs with it are not
  // a sign of thin data.
  for (std::size_t a = 0; a < names.size(); ++a) {
    for (std::size_t b = a + 1; b < names.size(); ++b) {
      if (static_cast<int>(a) == idle_class || static_cast<int>(b) == idle_class) continue;
      if (!testable[a] || !testable[b]) continue;
      const auto& counts = cv->counts();
      auto share = [&](std::size_t t, std::size_t p) {
        std::size_t total = 0;
        for (std::size_t k : counts[t]) total += k;
        return total ? static_cast<double>(counts[t][p]) / static_cast<double>(total) : 0.0;
      };
      const double ab = share(a, b), ba = share(b, a);
      if (std::max(ab, ba) < settings.confusion) continue;
      std::string why = pose_difference(table, static_cast<int>(a), static_cast<int>(b));
      out.push_back("classes '" + names[a] + "' and '" + names[b] +
                    "' are hard to tell apart: in cross-validation " + percent(ab) + " of '" +
                    names[a] + "' frames were answered '" + names[b] + "' and " + percent(ba) +
                    " the other way" + (why.empty() ? "" : "; " + why) +
                    ": add examples that show the difference, or merge the classes");
    }
  }
  return out;
}

}  // namespace puppet::trainer
