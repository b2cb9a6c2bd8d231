// PNG files of core::Image (libpng's simplified API): 8-bit grey or RGB, rows top-down.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "core/image.h"

namespace wg::image_io {

// The image as the bytes of a PNG file (grey stays grey, RGB stays RGB). Throws
// std::invalid_argument when the image is malformed (no pixels, 2 or 4+ channels, or data whose
// size is not width x height x channels) and std::runtime_error when libpng fails.
std::vector<std::uint8_t> EncodePng(const core::Image& image);

// Decodes the bytes of a PNG file: a grey PNG without alpha gives a 1-channel image, any other a
// 3-channel RGB image (alpha composited on black, 16-bit samples reduced to 8). Throws
// core::InputError(source, "", why) when the bytes are not a PNG libpng can read.
core::Image DecodePng(const std::uint8_t* bytes, std::size_t size, const std::string& source);

// Writes the image to `path` through core::AtomicFile (its folder made, the file appearing whole
// or not at all); `source` names the path's origin in errors (e.g. the flag "--image"). Throws
// core::InputError when the path cannot be written.
void WritePng(const core::Image& image, const std::string& path, const std::string& source);

// Reads the PNG at `path`; throws core::InputError naming the path when it cannot be opened or is
// not a PNG.
core::Image ReadPng(const std::string& path);

}  // namespace wg::image_io
