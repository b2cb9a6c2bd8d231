// Validators for command-line values, so that every flag is checked before any work starts and a
// bad value exits 2 naming the flag and the value. CLI11's own Range lets NaN through (every
// comparison with NaN is false) and its integer options wrap "-1" into a huge unsigned seed, so
// numbers are checked here as text: finite, within stated bounds, integers without overflow.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace wg::app {

// A finite real number within [lo, hi].
CLI::Validator FiniteIn(double lo, double hi);
// A finite real number within (lo, hi]: for durations, rates and steps that must be positive.
CLI::Validator FiniteAbove(double lo, double hi);
// An integer within [lo, hi], written in decimal.
CLI::Validator IntegerIn(long long lo, long long hi);
// A file to write: its extension is one of `extensions` (e.g. ".png") and the path is not a
// folder; its folder is created later, when the result is complete.
CLI::Validator OutputFile(const std::vector<std::string>& extensions);

// The largest offscreen image (the composed models' <visual><global offwidth offheight>).
constexpr int kMaxImageWidth = 1280, kMaxImageHeight = 960;
// Seeds are stored in scenarios as non-negative 32-bit integers.
constexpr long long kMaxSeed = 2147483647;

}  // namespace wg::app
