#include "project/project_names.h"

#include <algorithm>
#include <cctype>

namespace puppet::formats {

// Levenshtein distance in half-edits: a substitution that only changes case costs 1,
// every other edit 2.
static std::size_t half_edits(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = 2 * j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = 2 * i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      char x = a[i - 1], y = b[j - 1];
      std::size_t change = x == y ? 0
                           : std::tolower(static_cast<unsigned char>(x)) ==
                                   std::tolower(static_cast<unsigned char>(y))
                               ? 1
                               : 2;
      std::size_t best = std::min({row[j] + 2, row[j - 1] + 2, diagonal + change});
      diagonal = row[j];
      row[j] = best;
    }
  }
  return row[b.size()];
}

std::string closest_name(std::string_view name, const std::vector<std::string_view>& known) {
  constexpr std::size_t kLongest = 200;  // a mutated file may hold a huge key: don't compare it
  if (name.size() > kLongest) return "";
  std::size_t limit = 2 * std::max<std::size_t>(2, name.size() / 3);
  std::string best;
  std::size_t best_cost = limit + 1;
  for (std::string_view k : known) {
    std::size_t cost = half_edits(name, k);
    if (cost < best_cost) {
      best_cost = cost;
      best = std::string(k);
    }
  }
  return best;
}

std::string join_names(const std::vector<std::string_view>& names) {
  std::string out;
  for (std::string_view n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

}  // namespace puppet::formats
