#include "image_io/png.h"

#include <png.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/error.h"

namespace wg::image_io {
namespace {

png_image Header(int width, int height, int channels) {
  png_image header;
  std::memset(&header, 0, sizeof(header));
  header.version = PNG_IMAGE_VERSION;
  header.width = png_uint_32(width);
  header.height = png_uint_32(height);
  header.format = channels == 1 ? PNG_FORMAT_GRAY : PNG_FORMAT_RGB;
  return header;
}

void RequireWellFormed(const core::Image& image) {
  if (image.width <= 0 || image.height <= 0 || (image.channels != 1 && image.channels != 3) ||
      image.data.size() != std::size_t(image.width) * image.height * image.channels)
    throw std::invalid_argument("PNG encoding: malformed image " + std::to_string(image.width) +
                                " x " + std::to_string(image.height) + " x " +
                                std::to_string(image.channels) + " with " +
                                std::to_string(image.data.size()) + " bytes");
}

}  // namespace

std::vector<std::uint8_t> EncodePng(const core::Image& image) {
  RequireWellFormed(image);
  png_image header = Header(image.width, image.height, image.channels);
  const png_int_32 stride = png_int_32(image.width * image.channels);
  png_alloc_size_t size = 0;
  // first call: the size of the file; second: the file
  if (!png_image_write_to_memory(&header, nullptr, &size, 0, image.data.data(), stride, nullptr))
    throw std::runtime_error(std::string("PNG encoding failed: ") + header.message);
  std::vector<std::uint8_t> bytes(size);
  if (!png_image_write_to_memory(&header, bytes.data(), &size, 0, image.data.data(), stride,
                                 nullptr))
    throw std::runtime_error(std::string("PNG encoding failed: ") + header.message);
  bytes.resize(size);
  return bytes;
}

core::Image DecodePng(const std::uint8_t* bytes, std::size_t size, const std::string& source) {
  png_image header;
  std::memset(&header, 0, sizeof(header));
  header.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&header, bytes, size))
    throw core::InputError(source, "", std::string("not a readable PNG: ") + header.message);
  const bool grey = (header.format & (PNG_FORMAT_FLAG_COLOR | PNG_FORMAT_FLAG_ALPHA)) == 0;
  header.format = grey ? PNG_FORMAT_GRAY : PNG_FORMAT_RGB;
  core::Image image(int(header.width), int(header.height), grey ? 1 : 3);
  if (!png_image_finish_read(&header, nullptr, image.data.data(),
                             png_int_32(image.width * image.channels), nullptr)) {
    png_image_free(&header);
    throw core::InputError(source, "", std::string("corrupt PNG: ") + header.message);
  }
  return image;
}

void WritePng(const core::Image& image, const std::string& path, const std::string& source) {
  const std::vector<std::uint8_t> bytes = EncodePng(image);
  core::WriteFileAtomically(path, std::string(bytes.begin(), bytes.end()), source);
}

core::Image ReadPng(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(path, "", std::string("cannot open: ") + std::strerror(errno));
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
  return DecodePng(bytes.data(), bytes.size(), path);
}

}  // namespace wg::image_io
