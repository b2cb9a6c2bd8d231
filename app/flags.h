// Validators for command-line values, so that every flag is checked before any work starts and a
// bad value exits 2 naming the flag and the value. CLI11's own Range lets NaN through (every
// comparison with NaN is false) and its integer options wrap "-1" into a huge unsigned seed, so
// numbers are checked here as text: finite, within stated bounds, integers without overflow.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace wg::app {

// A finite real number within [lo, hi].
CLI::Validator FiniteIn(double lo, double hi);
// A finite real number within (lo, hi]: for durations, rates and steps that must be positive.
CLI::Validator FiniteAbove(double lo, double hi);
// An integer within [lo, hi], written in decimal.
CLI::Validator IntegerIn(long long lo, long long hi);
// A file to write: its extension is one of `extensions` (e.g. ".png"), the path is not a folder and
// its folder exists and is writable or can be made (core/atomic_file.h); the folder is made later,
// when the result is written.
CLI::Validator OutputFile(const std::vector<std::string>& extensions);
// A folder to write files into: a writable folder, or one that can be made.
CLI::Validator OutputFolder();

// The largest offscreen image (the composed models' <visual><global offwidth offheight>).
constexpr int kMaxImageWidth = 1280, kMaxImageHeight = 960;
// Seeds are stored in scenarios as non-negative 32-bit integers.
constexpr long long kMaxSeed = 2147483647;
// Worker threads of a command; more than this is a typing error, not a machine.
constexpr long long kMaxJobs = 64;
// Counts (candidates, rows) that end up in an int.
constexpr long long kMaxCount = 2147483647;

}  // namespace wg::app
