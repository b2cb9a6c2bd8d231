// PNG files: what is written reads back pixel for pixel, the file's header says what the PNG
// standard says it must (checked on the raw bytes, not through libpng), and a file that is not a
// PNG is named in the error.
#include "image_io/png.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"

namespace wg::image_io {
namespace {

namespace fs = std::filesystem;

// Every pixel distinct enough that a swapped channel, a flipped row or an off-by-one shows.
core::Image Pattern(int width, int height, int channels) {
  core::Image image(width, height, channels);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      for (int c = 0; c < channels; ++c)
        image.Row(y)[x * channels + c] = std::uint8_t(7 * x + 31 * y + 101 * c);
  return image;
}

std::uint32_t BigEndian32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return std::uint32_t(b[at]) << 24 | std::uint32_t(b[at + 1]) << 16 |
         std::uint32_t(b[at + 2]) << 8 | b[at + 3];
}

class PngFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("wg_png_test_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void WriteBytes(const fs::path& path, const std::string& bytes) {
    std::ofstream(path, std::ios::binary) << bytes;
  }
  fs::path dir_;
};

TEST(Png, TheHeaderNamesTheSizeAndColourTypeAsThePngStandardLaysThemOut) {
  const std::vector<std::uint8_t> rgb = EncodePng(Pattern(13, 5, 3));
  ASSERT_GT(rgb.size(), 33u);
  EXPECT_EQ(std::string(rgb.begin(), rgb.begin() + 8), "\x89PNG\r\n\x1a\n");
  EXPECT_EQ(std::string(rgb.begin() + 12, rgb.begin() + 16), "IHDR");
  EXPECT_EQ(BigEndian32(rgb, 16), 13u);           // width
  EXPECT_EQ(BigEndian32(rgb, 20), 5u);            // height
  EXPECT_EQ(rgb[24], 8);                          // bit depth
  EXPECT_EQ(rgb[25], 2);                          // colour type 2: RGB
  EXPECT_EQ(EncodePng(Pattern(4, 4, 1))[25], 0);  // colour type 0: grey
}

TEST(Png, RgbAndGreyImagesRoundTripExactly) {
  for (int channels : {1, 3}) {
    const core::Image image = Pattern(37, 11, channels);
    const std::vector<std::uint8_t> bytes = EncodePng(image);
    const core::Image back = DecodePng(bytes.data(), bytes.size(), "memory");
    EXPECT_EQ(back.width, 37);
    EXPECT_EQ(back.height, 11);
    EXPECT_EQ(back.channels, channels);
    EXPECT_EQ(back.data, image.data) << channels << " channels";
  }
}

TEST(Png, AMalformedImageIsRefused) {
  core::Image short_data = Pattern(4, 4, 3);
  short_data.data.pop_back();
  EXPECT_THROW(EncodePng(short_data), std::invalid_argument);
  EXPECT_THROW(EncodePng(core::Image()), std::invalid_argument);
  core::Image rgba(2, 2, 4);
  EXPECT_THROW(EncodePng(rgba), std::invalid_argument);
}

TEST_F(PngFileTest, WrittenFilesReadBackAndAppearWholeInTheirNewFolder) {
  const fs::path path = dir_ / "a" / "b" / "image.png";
  const core::Image image = Pattern(64, 48, 3);
  WritePng(image, path.string(), "--image");
  EXPECT_EQ(std::distance(fs::directory_iterator(path.parent_path()), {}), 1);  // no temporary
  const core::Image back = ReadPng(path.string());
  EXPECT_EQ(back.data, image.data);
}

TEST_F(PngFileTest, AFileThatIsNotAPngIsNamedInTheError) {
  const fs::path text = dir_ / "notes.png";
  WriteBytes(text, "this is not a picture");
  try {
    ReadPng(text.string());
    FAIL() << "a text file read as a PNG";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.source(), text.string());
    EXPECT_NE(std::string(e.what()).find("PNG"), std::string::npos) << e.what();
  }
}

TEST_F(PngFileTest, ATruncatedPngAndAMissingFileAreNamedInTheError) {
  const std::vector<std::uint8_t> bytes = EncodePng(Pattern(32, 32, 3));
  const fs::path cut = dir_ / "cut.png";
  WriteBytes(cut, std::string(bytes.begin(), bytes.begin() + bytes.size() / 2));
  try {
    ReadPng(cut.string());
    FAIL() << "half a PNG decoded";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.source(), cut.string());
  }
  const fs::path missing = dir_ / "missing.png";
  try {
    ReadPng(missing.string());
    FAIL() << "a missing file read";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.source(), missing.string());
  }
}

TEST_F(PngFileTest, AnUnwritablePathIsBadInputNamingItsSource) {
  const fs::path folder = dir_ / "folder.png";
  fs::create_directories(folder);
  try {
    WritePng(Pattern(4, 4, 3), folder.string(), "--image");
    FAIL() << "wrote a PNG onto a folder";
  } catch (const core::InputError& e) {
    EXPECT_EQ(e.source(), "--image");
  }
}

}  // namespace
}  // namespace wg::image_io
