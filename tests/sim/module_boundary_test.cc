// DESIGN.md: only sim/ and render/ may see MuJoCo. MuJoCo's headers sit in /usr/include, so the
// build alone cannot enforce it: this test reads every other source file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>

namespace {

TEST(ModuleBoundary, OnlySimAndRenderIncludeMujoco) {
  namespace fs = std::filesystem;
  const fs::path src = fs::path(WG_SOURCE_DIR) / "src";
  const std::regex include_mujoco(R"(#\s*include\s*[<"]mujoco/)");
  int checked = 0;
  for (const auto& entry : fs::recursive_directory_iterator(src)) {
    if (!entry.is_regular_file()) continue;
    const std::string ext = entry.path().extension().string();
    if (ext != ".h" && ext != ".cc") continue;
    const std::string module = fs::relative(entry.path(), src).begin()->string();
    std::ifstream in(entry.path());
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    ++checked;
    if (module == "sim") continue;
    EXPECT_FALSE(std::regex_search(text, include_mujoco)) << entry.path() << " includes MuJoCo";
  }
  EXPECT_GT(checked, 20);
}

}  // namespace
