// Every MJCF and URDF the project ships, and the composed model `sim --save-model` writes, is
// well-formed XML by the standard's rules, so strict parsers (Python's, libxml2) read them too.
// tinyxml2 is lenient about comments: XML forbids "--" inside <!-- -->, so that is checked apart.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/scenario.h"
#include "sim/scene_composer.h"

namespace wg::sim {
namespace {

namespace fs = std::filesystem;

// Empty when the text is well-formed, else what is wrong.
std::string XmlProblem(const std::string& text) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) return doc.ErrorStr();
  for (size_t open = text.find("<!--"); open != std::string::npos;
       open = text.find("<!--", open + 4)) {
    const size_t close = text.find("-->", open + 4);
    if (close == std::string::npos) return "unclosed comment";
    const size_t dashes = text.find("--", open + 4);
    if (dashes < close) {
      const size_t line = std::count(text.begin(), text.begin() + dashes, '\n') + 1;
      return "'--' inside a comment at line " + std::to_string(line);
    }
  }
  return "";
}

std::string Read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(XmlWellFormed, ShippedModelsAndScenes) {
  int checked = 0;
  for (const char* dir : {"models", "scenes"}) {
    for (const auto& e : fs::directory_iterator(fs::path(WG_SOURCE_DIR) / dir)) {
      const std::string ext = e.path().extension().string();
      if (ext != ".xml" && ext != ".urdf") continue;
      EXPECT_EQ(XmlProblem(Read(e.path())), "") << e.path();
      ++checked;
    }
  }
  EXPECT_GE(checked, 5);
}

TEST(XmlWellFormed, TheCheckCatchesDoubleDashesInComments) {
  EXPECT_EQ(XmlProblem("<a><!-- fine - text --></a>"), "");
  EXPECT_NE(XmlProblem("<a><!-- run --video-camera x --></a>"), "");
  EXPECT_NE(XmlProblem("<a><b></a>"), "");
}

TEST(XmlWellFormed, ComposedWorkcellAndHandOnlyModels) {
  const core::Scenario s = core::LoadScenario(std::string(WG_SOURCE_DIR) + "/scenes/lift_up.yaml");
  EXPECT_EQ(XmlProblem(ComposeWorkcellScene(s).xml), "");
  EXPECT_EQ(XmlProblem(ComposeHandOnlyScene(s.objects.at(0)).xml), "");
}

}  // namespace
}  // namespace wg::sim
