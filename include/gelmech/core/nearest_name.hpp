// "Did you mean": the valid name nearest to a misspelt one (a scene key, a command-line option), for messages.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace gelmech {

/// Levenshtein distance (insertions, deletions, substitutions; ASCII case folded).
inline std::size_t edit_distance(const std::string& a, const std::string& b) {
  auto lower = [](char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; };
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (lower(a[i - 1]) == lower(b[j - 1]) ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

/// The name in `names` nearest to `key`: the only one it begins ("dt" -> dt_fraction; at least 2 letters), else
/// the one within the fewest edits if that is near enough to be what was meant (at most a third of its letters
/// wrong, at most 3), else "".
inline std::string nearest_name(const std::string& key, const std::vector<std::string>& names) {
  std::string prefixed;
  int prefixes = 0;
  for (const auto& k : names)
    if (key.size() >= 2 && k.size() > key.size() && k.compare(0, key.size(), key) == 0) {
      prefixed = k;
      ++prefixes;
    }
  if (prefixes == 1) return prefixed;
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const auto& k : names) {
    const std::size_t d = edit_distance(key, k);
    if (d < best_d) {
      best_d = d;
      best = k;
    }
  }
  const std::size_t allowed = std::min<std::size_t>(3, std::max<std::size_t>(1, key.size() / 3));
  return best_d <= allowed ? best : std::string();
}

}  // namespace gelmech
