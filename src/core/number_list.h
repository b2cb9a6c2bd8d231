// Lists of numbers written as text: "x y z qw qx qy qz" on the command line, MJCF attributes.
#pragma once

#include <string>
#include <vector>

#include "core/pose.h"

namespace wg::core {

// Whitespace- and/or comma-separated finite numbers. Throws InputError(source, field) naming the
// first token that is not a finite number, or the count when `expected` >= 0 and it differs.
std::vector<double> ParseNumberList(const std::string& text, const std::string& source,
                                    const std::string& field, int expected = -1);

// "x y z qw qx qy qz" -> pose. Throws InputError(source, field) for a wrong count, a token that is
// not a number or a quaternion of zero norm.
Pose ParsePoseText(const std::string& text, const std::string& source,
                   const std::string& field = "");

}  // namespace wg::core
