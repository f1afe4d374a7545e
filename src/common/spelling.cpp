#include "viscon/common/spelling.h"

#include <algorithm>
#include <cctype>
#include <limits>
#include <utility>

namespace viscon {

int editDistance(std::string_view a, std::string_view b) {
  const std::size_t n = a.size(), m = b.size();
  // Three rows of the dynamic programme: i − 2, i − 1 and i.
  std::vector<int> two(m + 1), one(m + 1), row(m + 1);
  for (std::size_t j = 0; j <= m; ++j) one[j] = static_cast<int>(j);
  for (std::size_t i = 1; i <= n; ++i) {
    row[0] = static_cast<int>(i);
    for (std::size_t j = 1; j <= m; ++j) {
      const int cost = a[i - 1] == b[j - 1] ? 0 : 1;
      row[j] = std::min({one[j] + 1, row[j - 1] + 1, one[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        row[j] = std::min(row[j], two[j - 2] + 1);
    }
    std::swap(two, one);
    std::swap(one, row);
  }
  return one[m];
}

namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// One name begins the other and has at least 4 characters ("control_cone" for
// "control_cone_deg"): as near as one edit.
bool prefixOf(std::string_view a, std::string_view b) {
  if (a.size() > b.size()) std::swap(a, b);
  return a.size() >= 4 && b.substr(0, a.size()) == a;
}

}  // namespace

std::string nearestName(std::string_view name, const std::vector<std::string>& candidates) {
  const int limit = name.size() <= 4 ? 1 : 2;
  int best = std::numeric_limits<int>::max();
  std::string found;
  bool tie = false;
  for (const std::string& c : candidates) {
    if (c == name) continue;
    const int d = lower(c) == lower(name) ? 0 : prefixOf(name, c) ? 1 : editDistance(name, c);
    if (d < best) {
      best = d;
      found = c;
      tie = false;
    } else if (d == best) {
      tie = true;
    }
  }
  return best <= limit && !tie ? found : std::string();
}

std::string didYouMean(std::string_view name, const std::vector<std::string>& candidates) {
  const std::string n = nearestName(name, candidates);
  return n.empty() ? std::string() : "; did you mean '" + n + "'?";
}

}  // namespace viscon
