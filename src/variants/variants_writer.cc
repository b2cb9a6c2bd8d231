// WriteVariants: the files of `scenarios vary`.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/scenario_writer.h"
#include "variants/variants.h"

namespace wg::variants {
namespace {

namespace fs = std::filesystem;

std::string ReadFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw core::InputError(path, "workcell", "cannot read the workcell file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Scenario files already in `dir` that are not of this set.
void RefuseForeignScenarios(const std::string& dir, const std::vector<Variant>& variants) {
  if (!fs::is_directory(dir)) return;
  std::set<std::string> ours;
  for (const Variant& v : variants) ours.insert(v.name + ".yaml");
  std::vector<std::string> foreign;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".yaml" && !ours.count(e.path().filename().string()))
      foreign.push_back(e.path().filename().string());
  if (foreign.empty()) return;
  std::sort(foreign.begin(), foreign.end());
  std::string list;
  for (size_t i = 0; i < foreign.size() && i < 5; ++i) list += (i ? ", " : "") + foreign[i];
  if (foreign.size() > 5) list += ", ... (" + std::to_string(foreign.size()) + " files)";
  throw core::InputError("--out", "",
                         dir + " holds scenarios of another set (" + list +
                             "): choose an empty folder or remove them");
}

}  // namespace

void WriteVariants(const core::Scenario& base, const std::string& base_path,
                   const VaryOptions& options, const std::vector<Variant>& variants,
                   const std::string& dir) {
  RefuseForeignScenarios(dir, variants);
  // the workcell is copied beside the variants, so the folder stands alone
  const std::string workcell_name = fs::path(base.workcell).filename().string();
  const std::string workcell = (fs::path(dir) / workcell_name).string();
  core::WriteFileAtomically(workcell, ReadFile(base.workcell), "--out");
  nlohmann::json index = nlohmann::json::array();
  for (const Variant& v : variants) {
    core::Scenario s = v.scenario;
    s.workcell = workcell;
    const std::string header = "A variant of " + base.name + " (wrenchgrasp scenarios vary, seed " +
                               std::to_string(options.seed) + "): family " + v.family +
                               ", expected " + s.expect->outcome + ".";
    const std::string file = v.name + ".yaml";
    core::WriteFileAtomically((fs::path(dir) / file).string(),
                              core::ScenarioToYaml(s, {header, dir}), "--out");
    nlohmann::json entry = v.index;
    entry["file"] = file;
    index.push_back(entry);
  }
  std::vector<std::string> families = options.families;
  const nlohmann::json j = {{"generator", "wrenchgrasp scenarios vary"},
                            {"base", base_path},
                            {"base_name", base.name},
                            {"seed", options.seed},
                            {"n", options.n},
                            {"objects", options.objects > 0 ? options.objects : options.n},
                            {"object_mode", ObjectModeName(options.object_mode)},
                            {"families", families},
                            {"table_top_z", TableTopZ(*base.FindObject(base.task->object))},
                            {"workcell", workcell_name},
                            {"variants", index}};
  core::WriteFileAtomically((fs::path(dir) / "variants.json").string(), j.dump(2) + "\n", "--out");
}

}  // namespace wg::variants
