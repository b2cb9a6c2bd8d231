#include "core/number_list.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/error.h"

namespace wg::core {

std::vector<double> ParseNumberList(const std::string& text, const std::string& source,
                                    const std::string& field, int expected) {
  std::string s = text;
  std::replace(s.begin(), s.end(), ',', ' ');
  std::istringstream in(s);
  std::vector<double> v;
  std::string token;
  while (in >> token) {
    std::size_t used = 0;
    double x = 0;
    try {
      x = std::stod(token, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != token.size() || !std::isfinite(x))
      throw InputError(source, field, "'" + token + "' is not a finite number");
    v.push_back(x);
  }
  if (expected >= 0 && int(v.size()) != expected)
    throw InputError(
        source, field,
        "expected " + std::to_string(expected) + " numbers, got " + std::to_string(v.size()));
  return v;
}

Pose ParsePoseText(const std::string& text, const std::string& source, const std::string& field) {
  const std::vector<double> v = ParseNumberList(text, source, field);
  if (v.size() != 7)
    throw InputError(source, field,
                     "expected 7 numbers \"x y z qw qx qy qz\", got " + std::to_string(v.size()));
  const Eigen::Quaterniond q(v[3], v[4], v[5], v[6]);
  if (!(q.norm() > 1e-9)) throw InputError(source, field, "quaternion has zero norm");
  return MakePose({v[0], v[1], v[2]}, q);
}

}  // namespace wg::core
