// Runs the built `wrenchgrasp gws` on files in a temporary directory: exit codes and JSON fields.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "common/run_command.h"

namespace {

struct Result {
  int code = -1;
  std::string out;
};

Result RunGws(const std::string& args) {
  const auto r = wg::testing::RunCommand(std::string(WG_BINARY) + " gws " + args + " 2>/dev/null");
  return {r.code, r.output};
}

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/wg_gws_" + name;
  std::ofstream(path) << text;
  return path;
}

// The one-sided tripod of wrench_space_test: WQ(-z) = 1, WQ(+z) = 0, not force closure.
const char* kTripod = R"({"model": "pcwf", "mu": 0.5, "com": [0, 0, 0.02],
  "contacts": [{"p": [0.05, 0, 0], "n": [0, 0, 1]},
               {"p": [-0.025, 0.04330127018922193, 0], "n": [0, 0, 1]},
               {"p": [-0.025, -0.04330127018922193, 0], "n": [0, 0, 1]}]})";

TEST(GwsCli, JsonOutputHasTheIssueFields) {
  const std::string c = Write("tripod.json", kTripod);
  const std::string w =
      Write("w.json", R"({"wrenches": [[0, 0, -2, 0, 0, 0], [0, 0, 1, 0, 0, 0], [0,0,0,0,0,0]]})");
  const Result r = RunGws("--contacts " + c + " --wrenches " + w + " --json --planes");
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json j = nlohmann::json::parse(r.out);  // exactly one document
  EXPECT_EQ(j["force_closure"], false);
  EXPECT_EQ(j["epsilon"], 0.0);
  EXPECT_GT(j["volume"].get<double>(), 0);
  EXPECT_GT(j["n_planes"].get<int>(), 10);
  EXPECT_EQ(j["planes"].size(), j["n_planes"].get<size_t>());
  EXPECT_EQ(j["planes"][0]["n"].size(), 6u);
  ASSERT_EQ(j["wq"].size(), 3u);
  EXPECT_NEAR(j["wq"][0].get<double>(), 0.5, 1e-9);
  EXPECT_EQ(j["wq"][1].get<double>(), 0.0);
  EXPECT_TRUE(j["wq"][2].is_null());  // unbounded for the zero wrench
  EXPECT_EQ(j["M"].get<double>(), 0.0);
  EXPECT_NEAR(j["torque_scale"].get<double>(), 1 / std::hypot(0.05, 0.02), 1e-9);
}

TEST(GwsCli, TextOutputByDefault) {
  const Result r = RunGws("--contacts " + Write("tripod2.json", kTripod));
  ASSERT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("force closure: no"), std::string::npos) << r.out;
}

TEST(GwsCli, BadInputExitsTwo) {
  EXPECT_EQ(RunGws("--contacts /nonexistent/c.json").code, 2);
  EXPECT_EQ(RunGws("--contacts " + Write("bad.json", "{\"model\": ")).code, 2);
  EXPECT_EQ(RunGws("--contacts " + Write("nonunit.json",
                                         R"({"model": "fpc", "com": [0, 0, 0],
                                          "contacts": [{"p": [0, 0, 0], "n": [0, 0, 2]}]})"))
                .code,
            2);
  EXPECT_EQ(RunGws("--contacts " + Write("tripod3.json", kTripod) + " --wrenches " +
                   Write("w5.json", R"({"wrenches": [[1, 2, 3, 4, 5]]})"))
                .code,
            2);
  EXPECT_EQ(RunGws("").code, 2);  // --contacts is required
}

TEST(GwsCli, HullsBeyondTheLimitAreRefusedUpFront) {
  // 60 contacts x 8 edges = 480 primitive wrenches: over a limit of 400, refused before any hull
  std::string doc = R"({"model": "pcwf", "mu": 0.5, "com": [0, 0, 0], "contacts": [)";
  for (int i = 0; i < 60; ++i)
    doc += std::string(i ? "," : "") + "{\"p\": [0.03, " + std::to_string(-0.03 + 0.001 * i) +
           ", 0], \"n\": [-1, 0, 0]}";
  doc += "]}";
  const std::string c = Write("many.json", doc);
  const auto r = wg::testing::RunCommand(std::string(WG_BINARY) + " gws --contacts " + c +
                                         " --max-primitives 400 2>&1");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("480 primitive wrenches, more than --max-primitives 400"),
            std::string::npos)
      << r.output;
  // flags with values no hull can take are refused naming the flag
  EXPECT_EQ(RunGws("--contacts " + c + " --max-primitives 0").code, 2);
  EXPECT_EQ(RunGws("--contacts " + c + " --prune nan").code, 2);
}

}  // namespace
