// "Did you mean" for the project format's readers: the closest of a few known names to a
// misspelt one, by edit distance.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace puppet::formats {

// The known name nearest to `name` when it is close enough to be a typo (edit distance at
// most 2, or a third of the name's length for long names); "" otherwise. Case differences
// count as half an edit so "handleft" finds "HandLeft".
std::string closest_name(std::string_view name, const std::vector<std::string_view>& known);

// "a, b, c"
std::string join_names(const std::vector<std::string_view>& names);

}  // namespace puppet::formats
