// Outputs appear whole or not at all: written beside the target, renamed on success, removed with
// the folders made for them on failure; unusable paths are refused before anything is written.
#include "core/atomic_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.h"

namespace wg::core {
namespace {

namespace fs = std::filesystem;

class AtomicFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("wg_atomic_file_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // Names of everything below dir_ (files and folders), relative to it.
  std::vector<std::string> Entries() const {
    std::vector<std::string> out;
    for (const auto& e : fs::recursive_directory_iterator(dir_))
      out.push_back(fs::relative(e.path(), dir_).string());
    std::sort(out.begin(), out.end());
    return out;
  }
  fs::path dir_;
};

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST_F(AtomicFileTest, WritesTheWholeFileAndNothingElse) {
  const fs::path path = dir_ / "a" / "b" / "report.json";
  WriteFileAtomically(path.string(), "{}\n", "--report");
  EXPECT_EQ(Read(path), "{}\n");
  EXPECT_EQ(Entries(), (std::vector<std::string>{"a", "a/b", "a/b/report.json"}));
  // a second write replaces the first whole
  WriteFileAtomically(path.string(), "{\"x\": 1}\n", "--report");
  EXPECT_EQ(Read(path), "{\"x\": 1}\n");
  EXPECT_EQ(Entries().size(), 3u);
}

TEST_F(AtomicFileTest, TheTemporaryIsASiblingWithTheSameExtension) {
  AtomicFile file((dir_ / "video.mp4").string(), "--video");
  const fs::path temp = file.temp_path();
  EXPECT_EQ(temp.parent_path(), dir_);
  EXPECT_EQ(temp.extension(), ".mp4");
  EXPECT_NE(temp.filename(), "video.mp4");
  AtomicFile other((dir_ / "video.mp4").string(), "--video");
  EXPECT_NE(other.temp_path(), file.temp_path());
}

TEST_F(AtomicFileTest, AnUncommittedFileLeavesNothingNotEvenItsFolders) {
  const fs::path path = dir_ / "new" / "deeper" / "plot.png";
  {
    AtomicFile file(path.string(), "--plot");
    std::ofstream(file.temp_path()) << "half a plot";
    EXPECT_TRUE(fs::exists(file.temp_path()));
    EXPECT_FALSE(fs::exists(path));
  }
  EXPECT_TRUE(Entries().empty());
}

TEST_F(AtomicFileTest, AFolderItDidNotMakeStays) {
  fs::create_directories(dir_ / "kept");
  std::ofstream(dir_ / "kept" / "other.txt") << "x";
  {
    AtomicFile file((dir_ / "kept" / "log.csv").string(), "--log");
    std::ofstream(file.temp_path()) << "t\n";
  }
  EXPECT_EQ(Entries(), (std::vector<std::string>{"kept", "kept/other.txt"}));
}

TEST_F(AtomicFileTest, CommitWithoutWritingIsAnError) {
  AtomicFile file((dir_ / "x.json").string(), "--report");
  EXPECT_THROW(file.Commit(), InputError);
  EXPECT_TRUE(Entries().empty());
}

TEST_F(AtomicFileTest, UnusablePathsAreRefusedNamingTheSourceAndThePath) {
  std::ofstream(dir_ / "plain.txt") << "x";
  fs::create_directories(dir_ / "folder.json");
  EXPECT_EQ(OutputFileProblem((dir_ / "ok" / "r.json").string()), "");
  EXPECT_NE(OutputFileProblem((dir_ / "folder.json").string()).find("is a folder"),
            std::string::npos);
  EXPECT_NE(
      OutputFileProblem((dir_ / "plain.txt" / "sub" / "r.json").string()).find("not a folder"),
      std::string::npos);
  EXPECT_NE(OutputFileProblem("").find("names no file"), std::string::npos);
  EXPECT_NE(OutputFileProblem("/dev/null").find("not a regular file"), std::string::npos);
  EXPECT_EQ(OutputFolderProblem((dir_ / "new" / "grasps").string()), "");
  EXPECT_NE(OutputFolderProblem((dir_ / "plain.txt").string()).find("not a folder"),
            std::string::npos);
  try {
    AtomicFile file((dir_ / "folder.json").string(), "--report");
    FAIL() << "a folder was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "--report");
    EXPECT_NE(std::string(e.what()).find("folder.json"), std::string::npos) << e.what();
  }
  EXPECT_EQ(Entries(), (std::vector<std::string>{"folder.json", "plain.txt"}));
}

}  // namespace
}  // namespace wg::core
