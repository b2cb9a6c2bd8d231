// Runs the built `wrenchgrasp perceive`: one JSON document, the default box localised, the image,
// seeded noise, exit codes.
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

Result RunPerceive(const std::string& args) {
  const auto r =
      wg::testing::RunCommand(std::string(WG_BINARY) + " perceive " + args + " 2>/dev/null");
  return {r.code, r.output};
}

TEST(PerceiveCli, JsonReportOfTheDefaultScenario) {
  const std::string png = ::testing::TempDir() + "/wg_perceive.png";
  std::remove(png.c_str());
  const Result r = RunPerceive("scenes/lift_up.yaml --json --image " + png);
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json doc = nlohmann::json::parse(r.out);  // exactly one document
  ASSERT_EQ(doc["objects"].size(), 1u);
  const auto& box = doc["objects"][0];
  EXPECT_EQ(box["name"], "box");
  EXPECT_TRUE(box["localised"].get<bool>());
  EXPECT_LT(box["position_error_m"].get<double>(), 0.005);
  EXPECT_LT(box["rotation_error_deg"].get<double>(), 2.0);
  EXPECT_GE(box["markers_used"].size(), 1u);
  ASSERT_GE(doc["markers"].size(), 1u);
  for (const auto& m : doc["markers"]) {
    EXPECT_EQ(m["X_WM"].size(), 7u);
    EXPECT_EQ(m["true_X_WM"].size(), 7u);
    EXPECT_EQ(m["object"], "box");
  }
  EXPECT_GT(doc["timings_ms"]["render"].get<double>(), 0);
  EXPECT_GT(doc["timings_ms"]["detection"].get<double>(), 0);
  std::ifstream image(png, std::ios::binary);
  char magic[4] = {};
  image.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

TEST(PerceiveCli, SeededNoiseIsReproducible) {
  const Result a = RunPerceive("scenes/lift_up.yaml --json --noise 4 --seed 5");
  const Result b = RunPerceive("scenes/lift_up.yaml --json --noise 4 --seed 5");
  ASSERT_EQ(a.code, 0);
  auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
  EXPECT_EQ(ja["objects"][0]["X_WO"], jb["objects"][0]["X_WO"]);
  EXPECT_EQ(ja["noise"]["seed"], 5);
  EXPECT_LT(ja["objects"][0]["position_error_m"].get<double>(), 0.005);
}

// The default search on a decimated image localises the box where one full-resolution pass does.
TEST(PerceiveCli, TheSearchPassKeepsTheFullResolutionPose) {
  const Result one = RunPerceive("scenes/lift_up.yaml --json --search-decimate 1");
  const Result two = RunPerceive("scenes/lift_up.yaml --json");
  ASSERT_EQ(one.code, 0);
  ASSERT_EQ(two.code, 0);
  const auto a = nlohmann::json::parse(one.out), b = nlohmann::json::parse(two.out);
  ASSERT_EQ(a["markers"].size(), b["markers"].size());
  for (std::size_t i = 0; i < a["markers"].size(); ++i)
    EXPECT_EQ(a["markers"][i]["id"], b["markers"][i]["id"]);
  const auto& pa = a["objects"][0]["X_WO"];
  const auto& pb = b["objects"][0]["X_WO"];
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(pa[i].get<double>(), pb[i].get<double>(), 1e-4);
  for (int i = 3; i < 7; ++i) EXPECT_NEAR(pa[i].get<double>(), pb[i].get<double>(), 1e-4);
}

TEST(PerceiveCli, BadInputExitsTwo) {
  EXPECT_EQ(RunPerceive("no_such_scenario.yaml").code, 2);
  EXPECT_EQ(RunPerceive("scenes/lift_up.yaml --noise -1").code, 2);
  EXPECT_EQ(RunPerceive("scenes/lift_up.yaml --search-decimate 0.5").code, 2);
}

}  // namespace
