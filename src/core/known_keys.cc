#include "core/known_keys.h"

#include <algorithm>
#include <numeric>

#include "core/error.h"

namespace wg::core {
namespace {

// Optimal string alignment distance: Levenshtein plus the swap of two neighbours, the commonest
// typing error ("frictoin").
size_t EditDistance(const std::string& a, const std::string& b) {
  std::vector<std::vector<size_t>> d(a.size() + 1, std::vector<size_t>(b.size() + 1));
  for (size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
  for (size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    for (size_t j = 1; j <= b.size(); ++j) {
      const size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  }
  return d[a.size()][b.size()];
}

}  // namespace

std::string ClosestName(const std::string& name, const std::vector<std::string>& candidates) {
  std::string best;
  size_t best_distance = std::max<size_t>(1, name.size() / 3) + 1;
  for (const std::string& c : candidates) {
    const size_t d = EditDistance(name, c);
    if (d < best_distance) best_distance = d, best = c;
  }
  return best;
}

void CheckKeys(const std::vector<std::string>& present, const std::vector<std::string>& known,
               const std::string& source, const std::string& path) {
  for (size_t i = 0; i < present.size(); ++i) {
    const std::string& key = present[i];
    const std::string field = path.empty() ? key : path + "." + key;
    if (std::find(present.begin(), present.begin() + i, key) != present.begin() + i)
      throw InputError(source, field, "duplicate key '" + key + "'");
    if (std::find(known.begin(), known.end(), key) != known.end()) continue;
    std::string message = "unknown key '" + key + "'";
    const std::string closest = ClosestName(key, known);
    if (!closest.empty()) message += " (did you mean '" + closest + "'?)";
    message += "; known keys: ";
    for (size_t i = 0; i < known.size(); ++i) message += (i ? ", " : "") + known[i];
    throw InputError(source, field, message);
  }
}

}  // namespace wg::core
