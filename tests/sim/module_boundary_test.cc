// Only sim/ and render/ may see MuJoCo. MuJoCo's headers sit in /usr/include, so the build alone
// cannot enforce it: this test reads every other source file of src/, app/ and bench/. The
// command line and the benchmarks use MuJoCo only through the sim and render APIs: they neither
// include its headers nor call or name its API (a MuJoCo header reaches them through sim/).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::regex& IncludeMujoco() {
  static const std::regex r(R"(#\s*include\s*[<"]mujoco/)");
  return r;
}

// mj_step, mjv_updateScene, mjOBJ_BODY, mjtNum, mjModel, mjvScene, ...
const std::regex& MujocoApi() {
  static const std::regex r(
      R"(\b(mj[a-z]?_[a-z]\w*|mj[A-Z]+_[A-Z]\w*|mjt[A-Z]\w*|mj[a-z]?[A-Z][a-z]\w*)\b)");
  return r;
}

struct Scan {
  int files = 0;
  std::vector<std::string> violations;
};

// Every .h/.cc under root except in the top-level folders `allowed`; `api` also rejects MuJoCo
// names.
Scan ScanTree(const fs::path& root, const std::vector<std::string>& allowed, bool api) {
  Scan scan;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    if (!entry.is_regular_file()) continue;
    const std::string ext = entry.path().extension().string();
    if (ext != ".h" && ext != ".cc") continue;
    const std::string top = fs::relative(entry.path(), root).begin()->string();
    if (std::find(allowed.begin(), allowed.end(), top) != allowed.end()) continue;
    std::ifstream in(entry.path());
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    ++scan.files;
    std::smatch m;
    if (std::regex_search(text, m, IncludeMujoco()))
      scan.violations.push_back(entry.path().string() + " includes MuJoCo");
    else if (api && std::regex_search(text, m, MujocoApi()))
      scan.violations.push_back(entry.path().string() + " uses MuJoCo's " + m.str());
  }
  return scan;
}

void ExpectClean(const Scan& scan, int min_files) {
  EXPECT_GE(scan.files, min_files);
  for (const std::string& v : scan.violations) ADD_FAILURE() << v;
}

const fs::path kSource(WG_SOURCE_DIR);

TEST(ModuleBoundary, OnlySimIncludesMujocoInSrc) {
  ExpectClean(ScanTree(kSource / "src", {"sim"}, false), 20);
}

TEST(ModuleBoundary, AppUsesMujocoOnlyThroughSimAndRender) {
  ExpectClean(ScanTree(kSource / "app", {}, true), 10);
}

TEST(ModuleBoundary, BenchUsesMujocoOnlyThroughSimAndRender) {
  ExpectClean(ScanTree(kSource / "bench", {}, true), 6);
}

TEST(ModuleBoundary, TheScanFindsViolations) {
  const fs::path dir =
      fs::temp_directory_path() / ("wg_module_boundary_test." + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "sim");
  std::ofstream(dir / "a.cc") << "#include <mujoco/mujoco.h>\n";
  std::ofstream(dir / "b.cc") << "void F(mjData* d) { mj_forward(nullptr, d); }\n";
  std::ofstream(dir / "c.cc") << "// mjcf_path names no MuJoCo API\nint mjcf_path = 0;\n";
  std::ofstream(dir / "sim" / "d.cc") << "#include <mujoco/mujoco.h>\n";
  EXPECT_EQ(ScanTree(dir, {"sim"}, false).violations.size(), 1u);
  const Scan with_api = ScanTree(dir, {"sim"}, true);
  EXPECT_EQ(with_api.files, 3);
  EXPECT_EQ(with_api.violations.size(), 2u);
  fs::remove_all(dir);
}

}  // namespace
