// The data-folder search: override, installed layout, build-tree marker, and the error that names
// every path tried. Each case builds its own tree under a temporary folder.
#include "core/data_dir.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"

namespace wg::core {
namespace {

namespace fs = std::filesystem;

class DataDirTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("wg_data_dir_test_" + std::to_string(getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  fs::path Data(const std::string& where) {
    fs::create_directories(root_ / where / "models");
    return root_ / where;
  }
  std::string Binary(const std::string& where) {
    fs::create_directories(root_ / where);
    return (root_ / where / "wrenchgrasp").string();
  }
  void Marker(const std::string& where, const fs::path& source) {
    std::ofstream(root_ / where / kBuildTreeMarker) << source.string() << "\n";
  }
  fs::path root_;
};

TEST_F(DataDirTest, InstalledLayoutIsShareBesideBin) {
  const fs::path share = Data("prefix/share/wrenchgrasp");
  EXPECT_EQ(FindDataDir("", Binary("prefix/bin")), share.string());
}

TEST_F(DataDirTest, BuildTreeMarkerBesideOrUpToTwoFoldersAbove) {
  const fs::path source = Data("src");
  const std::string main_binary = Binary("build");
  Marker("build", source);
  EXPECT_EQ(FindDataDir("", main_binary), source.string());
  EXPECT_EQ(FindDataDir("", Binary("build/tests/core")), source.string());
  // three folders below the marker is out of reach
  EXPECT_THROW(FindDataDir("", Binary("build/a/b/c")), InputError);
}

TEST_F(DataDirTest, InstalledLayoutWinsOverAMarker) {
  const fs::path share = Data("prefix/share/wrenchgrasp");
  const std::string binary = Binary("prefix/bin");
  Marker("prefix/bin", Data("src"));
  EXPECT_EQ(FindDataDir("", binary), share.string());
}

TEST_F(DataDirTest, OverrideWinsAndMustHoldModels) {
  const fs::path other = Data("elsewhere");
  Data("prefix/share/wrenchgrasp");
  const std::string binary = Binary("prefix/bin");
  EXPECT_EQ(FindDataDir(other.string(), binary), other.string());
  fs::create_directories(root_ / "empty");
  try {
    FindDataDir((root_ / "empty").string(), binary);
    FAIL() << "an override without models/ was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(kDataDirVariable), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("empty"), std::string::npos) << e.what();
  }
}

TEST_F(DataDirTest, NothingFoundNamesEveryPathTried) {
  const std::string binary = Binary("lonely/bin");
  Marker("lonely/bin", root_ / "gone");  // a marker naming a source folder that no longer exists
  try {
    FindDataDir("", binary);
    FAIL() << "found data where there is none";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find((root_ / "lonely/share/wrenchgrasp").string()), std::string::npos) << what;
    EXPECT_NE(what.find((root_ / "gone").string()), std::string::npos) << what;
    EXPECT_NE(what.find((root_ / "lonely" / kBuildTreeMarker).string()), std::string::npos) << what;
    EXPECT_NE(what.find(kDataDirVariable), std::string::npos) << what;
  }
}

TEST(DataDir, ThisTestBinaryFindsTheSourceTreeThroughTheBuildMarker) {
  // tests build into build/tests/<module>/, two folders below the build tree's marker
  if (std::getenv(kDataDirVariable)) GTEST_SKIP() << kDataDirVariable << " is set";
  EXPECT_EQ(fs::path(DataDir()), fs::path(WG_SOURCE_DIR).lexically_normal());
}

}  // namespace
}  // namespace wg::core
