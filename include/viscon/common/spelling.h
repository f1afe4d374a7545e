// "Did you mean" suggestions for misspelt keys and names.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace viscon {

/// Optimal string alignment distance between `a` and `b` (insertions, deletions,
/// substitutions and transpositions of adjacent characters each cost 1).
int editDistance(std::string_view a, std::string_view b);

/// The candidate nearest to `name` when it is a near miss (distance at most 1 for names
/// of up to 4 characters, 2 for longer ones; equal ignoring case; or one beginning the
/// other, at least 4 characters long); empty otherwise or when two candidates are equally
/// near.
std::string nearestName(std::string_view name, const std::vector<std::string>& candidates);

/// "; did you mean 'NEAREST'?" when there is a near miss, else "".
std::string didYouMean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace viscon
