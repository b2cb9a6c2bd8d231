// Unknown keys in input files are errors: a misspelt key ("frictoin") must not load silently with
// the field's default. Every reader of a map-shaped format (scenario, plan, contacts) lists the
// keys it knows and rejects the rest, naming the closest known key.
#pragma once

#include <string>
#include <vector>

namespace wg::core {

// The candidate closest to `name` by edit distance (insertions, deletions, substitutions and
// swaps of neighbours), or "" when none is within about a third of the name's length (then a
// suggestion would only confuse).
std::string ClosestName(const std::string& name, const std::vector<std::string>& candidates);

// Throws InputError(source, path.key, "unknown key 'key' (did you mean 'known'?); known keys:
// ...") for the first of `present` that is not in `known`, and "duplicate key" for a key present
// twice (YAML parsers keep one of the two values silently).
void CheckKeys(const std::vector<std::string>& present, const std::vector<std::string>& known,
               const std::string& source, const std::string& path);

}  // namespace wg::core
