// Workcell copies that provoke what the physics must not survive, shared by the simulation, episode
// and command-line tests so that every test provokes the same failure.
#pragma once

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace wg::testing {

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A hidden stiff spring integrated explicitly (omega dt of about 300): it grows by orders of
// magnitude a step, so the physics diverges within the first steps.
inline std::string WithUnstableSpring(std::string xml) {
  return xml.insert(xml.rfind("</worldbody>"),
                    R"(<body name="unstable" pos="0 0 -5"><joint type="hinge" axis="0 1 0"
    stiffness="1e8" springref="0.01"/><geom type="sphere" size="0.05" mass="1" contype="0"
    conaffinity="0" rgba="0 0 0 0"/></body>)");
}

// The workcell with its <size> element replaced, e.g. <size njmax="500" nconmax="1"/>.
inline std::string WithBufferSizes(const std::string& xml, const std::string& size_element) {
  return std::regex_replace(xml, std::regex("<size [^>]*/>"), size_element);
}

}  // namespace wg::testing
