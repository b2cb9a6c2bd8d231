#include "grasp_bench/suite.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "core/error.h"
#include "core/known_keys.h"

namespace wg::grasp_bench {
namespace {

template <typename T>
T Get(const YAML::Node& root, const std::string& key, const T& fallback, const std::string& file) {
  const YAML::Node n = root[key];
  if (!n) return fallback;
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw core::InputError(file, key, "cannot read '" + YAML::Dump(n) + "' as a value of this key");
  }
}

int GetCount(const YAML::Node& root, const std::string& key, int fallback, int lo, int hi,
             const std::string& file) {
  const int v = Get<int>(root, key, fallback, file);
  if (v < lo || v > hi)
    throw core::InputError(
        file, key,
        std::to_string(v) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

}  // namespace

Suite LoadSuite(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw core::InputError(path, "", "cannot open the suite file");
  } catch (const YAML::Exception& e) {
    throw core::InputError(path, "", std::string("not YAML: ") + e.what());
  }
  if (!root.IsMap()) throw core::InputError(path, "", "a suite is a YAML map");
  std::vector<std::string> keys;
  for (const auto& kv : root) keys.push_back(kv.first.as<std::string>());
  core::CheckKeys(keys,
                  {"name", "base", "object_mode", "objects", "families", "tasks_per_family",
                   "sample_grasps", "verify_trials", "shake", "seed"},
                  path, "");
  Suite s;
  s.file = path;
  s.name = Get<std::string>(root, "name", std::filesystem::path(path).stem().string(), path);
  const std::string base = Get<std::string>(root, "base", "", path);
  if (base.empty()) throw core::InputError(path, "base", "missing: the base scenario's path");
  s.base = core::ResolvePath(base, std::filesystem::path(path).parent_path().string());
  if (!std::filesystem::exists(s.base))
    throw core::InputError(
        path, "base",
        "'" + base + "' not found (a relative path is taken from the suite's folder)");
  const std::string mode = Get<std::string>(root, "object_mode", "new", path);
  if (mode != "new" && mode != "perturb")
    throw core::InputError(path, "object_mode", "'" + mode + "': use new or perturb");
  s.object_mode = mode == "new" ? variants::ObjectMode::kNew : variants::ObjectMode::kPerturb;
  s.objects = GetCount(root, "objects", s.objects, 1, 10000, path);
  s.families = Get<std::vector<std::string>>(root, "families", s.families, path);
  if (s.families.empty()) throw core::InputError(path, "families", "empty");
  for (const std::string& f : s.families) {
    const auto& known = variants::KnownFamilies();
    if (std::find(known.begin(), known.end(), f) == known.end())
      throw core::InputError(path, "families", "unknown family '" + f + "'");
  }
  s.tasks_per_family = GetCount(root, "tasks_per_family", s.tasks_per_family, 1, 10000, path);
  s.sample_grasps = GetCount(root, "sample_grasps", s.sample_grasps, 0, 100000, path);
  s.verify_trials = GetCount(root, "verify_trials", s.verify_trials, 1, 1000, path);
  s.shake = Get<bool>(root, "shake", s.shake, path);
  const int64_t seed = Get<int64_t>(root, "seed", 1, path);
  if (seed < 0) throw core::InputError(path, "seed", "negative");
  s.seed = uint64_t(seed);
  return s;
}

nlohmann::json SuiteJson(const Suite& s) {
  return {{"name", s.name},
          {"base", std::filesystem::path(s.base).filename().string()},
          {"object_mode", variants::ObjectModeName(s.object_mode)},
          {"objects", s.objects},
          {"families", s.families},
          {"tasks_per_family", s.tasks_per_family},
          {"sample_grasps", s.sample_grasps},
          {"verify_trials", s.verify_trials},
          {"shake", s.shake},
          {"seed", s.seed}};
}

std::vector<Case> SuiteCases(const Suite& s) {
  const core::Scenario base = core::LoadScenario(s.base);
  std::vector<Case> cases;
  for (const std::string& family : s.families) {
    variants::VaryOptions o;
    o.n = s.objects * s.tasks_per_family;
    o.seed = s.seed;
    o.objects = s.objects;
    o.object_mode = s.object_mode;
    o.families = {family};
    for (variants::Variant& v : variants::GenerateVariants(base, o)) {
      Case c;
      c.index = int(cases.size());
      c.name = v.name;
      c.family = v.family;
      c.object_index = v.object_index;
      c.scenario = std::move(v.scenario);
      cases.push_back(std::move(c));
    }
  }
  return cases;
}

}  // namespace wg::grasp_bench
