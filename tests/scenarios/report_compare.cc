// Compares two run reports with the wall-clock fields set aside (they differ between any two runs
// on a loaded machine): every other field must be identical, bit for bit.
// Usage: report_compare A.json B.json   exit 0 when equal, 1 listing the differing paths, 2 on
// unreadable input.
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>

namespace {

using nlohmann::json;

bool IsWallClockField(const std::string& key) {
  return key.find("wall") != std::string::npos || key == "physics_real_time_factor";
}

void DropWallClock(json& j) {
  if (j.is_object()) {
    for (auto it = j.begin(); it != j.end();)
      if (IsWallClockField(it.key())) {
        it = j.erase(it);
      } else {
        DropWallClock(*it);
        ++it;
      }
  } else if (j.is_array()) {
    for (auto& e : j) DropWallClock(e);
  }
}

bool Read(const char* path, json& out) {
  std::ifstream in(path);
  if (!in) return false;
  try {
    out = json::parse(in);
  } catch (const json::exception&) {
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: report_compare A.json B.json\n";
    return 2;
  }
  json a, b;
  if (!Read(argv[1], a) || !Read(argv[2], b)) {
    std::cerr << "report_compare: cannot read " << argv[1] << " or " << argv[2] << "\n";
    return 2;
  }
  DropWallClock(a);
  DropWallClock(b);
  const json patch = json::diff(a, b);
  if (patch.empty()) return 0;
  for (const auto& op : patch) std::cout << op["op"] << " " << op["path"] << "\n";
  return 1;
}
