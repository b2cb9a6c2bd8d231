// wrenchgrasp scenarios vary: seeded variants of a base scenario (src/variants).
#include <iostream>
#include <memory>
#include <sstream>

#include "app/commands.h"
#include "app/flags.h"
#include "core/error.h"
#include "core/scenario.h"
#include "variants/variants.h"

namespace wg::app {
namespace {

struct VaryCli {
  std::string base, out, families = "lift,rotate_x,rotate_y,push", object_mode = "perturb";
  long long seed = 1;
  int n = 1, objects = 0;
};

std::vector<std::string> SplitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

int Vary(const VaryCli& c) {
  const core::Scenario base = core::LoadScenario(c.base);
  variants::VaryOptions o;
  o.n = c.n;
  o.seed = uint64_t(c.seed);
  o.objects = c.objects;
  o.families = SplitList(c.families);
  o.object_mode =
      c.object_mode == "new" ? variants::ObjectMode::kNew : variants::ObjectMode::kPerturb;
  const std::vector<variants::Variant> vs = variants::GenerateVariants(base, o);
  variants::WriteVariants(base, c.base, o, vs, c.out);
  std::cout << "wrote " << vs.size() << " variants of " << base.name << " ("
            << (c.objects > 0 ? c.objects : c.n) << " objects, " << c.object_mode << ") to "
            << c.out << " (index: " << c.out << "/variants.json)\n";
  return 0;
}

}  // namespace

void RegisterScenarios(CLI::App& root, Registry& registry) {
  CLI::App* group = root.add_subcommand("scenarios", "Make scenarios: `scenarios vary`");
  group->require_subcommand(1);
  auto c = std::make_shared<VaryCli>();
  CLI::App* sub = group->add_subcommand(
      "vary",
      "Write N seeded variants of BASE.yaml to DIR: DIR/<family>_<NNNN>.yaml (scenario name = "
      "the stem, expect: the family's outcome), a copy of the base's workcell (the folder stands "
      "alone) and DIR/variants.json (per variant its file, family, object, pose and task "
      "parameters, seed and expected outcome). The same seed gives the same bytes. Variant i has "
      "family i mod |families| and object i mod K. Everything else (workcell, robot, camera, "
      "planner, verify) is the base's. Ranges:\n" +
          variants::RangesText());
  sub->add_option("base", c->base, "Base scenario (YAML) with a task")->required();
  sub->add_option("--n", c->n, "Number of variants")->required()->check(IntegerIn(1, 100000));
  sub->add_option("--seed", c->seed, "Generator seed")->required()->check(IntegerIn(0, kMaxSeed));
  sub->add_option("--out", c->out, "Folder to write to (DIR)")->required()->check(OutputFolder());
  sub->add_option("--families", c->families,
                  "Comma-separated task families: lift, rotate_x, rotate_y, push (the default), "
                  "rotate_z, carry (expected to succeed), slippery, heavy, pull (deliberate "
                  "losses, expected to fail)")
      ->capture_default_str();
  sub->add_option("--objects", c->objects,
                  "K distinct cuboids shared round-robin by the variants, so that grasp sets are "
                  "shared (default K = N)")
      ->check(IntegerIn(1, 100000));
  sub->add_option("--object-mode", c->object_mode,
                  "perturb: each side of BASE's object within +-15 %; new: another cuboid "
                  "0.045-0.08 x 0.045-0.08 x 0.15-0.24 m")
      ->capture_default_str()
      ->check(CLI::IsMember({"perturb", "new"}));
  registry.emplace_back(sub, [c] { return Vary(*c); });
}

}  // namespace wg::app
