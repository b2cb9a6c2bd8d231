// `wrenchgrasp gws`: the grasp wrench space and task-oriented quality of one contact set.
#include <spdlog/spdlog.h>

#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "app/commands.h"
#include "app/flags.h"
#include "core/error.h"
#include "grasp/contacts_json.h"
#include "grasp/quality.h"
#include "grasp/wrench_space.h"

namespace wg::app {
namespace {

struct GwsArgs {
  std::string contacts;
  std::string wrenches;
  std::string norm = "l1";
  double prune = 1e-6;
  double merge = 0;
  bool json = false;
  bool planes = false;
  long long max_primitives = 800;
};

// Where the torque scale came from (the precedence of grasp::TorqueScale).
std::string TorqueScaleSource(const grasp::ContactSet& set) {
  if (set.torque_scale) return "torque_scale";
  if (set.r_max) return "1/r_max";
  return set.contacts.empty() ? "default 1" : "1/max contact distance from com";
}

// JSON has no infinity: an unbounded WQ is written as null.
nlohmann::json Number(double x) { return std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(); }

int Run(const GwsArgs& args) {
  const grasp::ContactSet set = grasp::ReadContactsFile(args.contacts);
  // the hull's cost grows steeply with its points (400 contacts x 8 edges took 48 s): refuse up
  // front instead of running for hours
  const long long primitives = (long long)set.contacts.size() * set.params.cone_edges;
  if (primitives > args.max_primitives)
    throw core::InputError(
        args.contacts, "contacts",
        std::to_string(set.contacts.size()) + " contacts x " +
            std::to_string(set.params.cone_edges) + " cone edges = " + std::to_string(primitives) +
            " primitive wrenches, more than " + "--max-primitives " +
            std::to_string(args.max_primitives) + " (raise it to build this hull anyway)");
  grasp::WrenchMatrix W(6, 0);
  if (!args.wrenches.empty()) W = grasp::ReadWrenchesFile(args.wrenches);

  grasp::GwsOptions options;
  options.norm = args.norm == "linf" ? grasp::GwsNorm::kLInf : grasp::GwsNorm::kL1;
  options.prune_distance = args.prune;
  options.merge_tolerance = args.merge;
  const grasp::WrenchSpace gws = grasp::BuildWrenchSpace(set, options);
  if (!gws.status) spdlog::warn("GWS not built: {}", gws.status.reason);

  std::vector<double> wq;
  for (int j = 0; j < W.cols(); ++j) wq.push_back(grasp::WrenchQuality(gws, W.col(j)));
  const double M = grasp::MinQuality(gws, W);

  if (args.json) {
    nlohmann::json out;
    out["ok"] = gws.status.ok;
    out["error"] = gws.status.reason;
    out["norm"] = args.norm;
    out["force_closure"] = gws.force_closure;
    out["reason"] = gws.reason;
    out["epsilon"] = gws.epsilon;
    out["volume"] = gws.volume;
    out["n_planes"] = gws.n_planes();
    out["rank"] = gws.rank;
    out["n_primitives"] = gws.n_primitives;
    out["torque_scale"] = gws.torque_scale;
    out["torque_scale_source"] = TorqueScaleSource(set);
    nlohmann::json wq_json = nlohmann::json::array();
    for (double a : wq) wq_json.push_back(Number(a));
    out["wq"] = wq_json;
    out["M"] = Number(M);
    if (args.planes) {
      nlohmann::json planes = nlohmann::json::array();
      for (int i = 0; i < gws.n_planes(); ++i) {
        nlohmann::json n = nlohmann::json::array();
        for (int k = 0; k < 6; ++k) n.push_back(gws.normals(i, k));
        planes.push_back({{"n", n}, {"d", gws.offsets(i)}});
      }
      out["planes"] = planes;
    }
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << "contacts: " << set.contacts.size() << " ("
              << grasp::ContactModelName(set.params.model) << ", mu " << set.params.mu << ", "
              << set.params.cone_edges << " cone edges)\n"
              << "GWS: " << (args.norm == "linf" ? "L-infinity" : "L1") << ", " << gws.n_primitives
              << " wrenches after pruning, rank " << gws.rank << ", " << gws.n_planes()
              << " planes\n"
              << "torque scale: " << gws.torque_scale << " 1/m (" << TorqueScaleSource(set)
              << ")\n";
    if (!gws.status) std::cout << "hull failed: " << gws.status.reason << "\n";
    std::cout << "force closure: " << (gws.force_closure ? "yes" : "no")
              << (gws.reason.empty() ? "" : " (" + gws.reason + ")") << "\n"
              << "epsilon: " << gws.epsilon << "\n"
              << "volume: " << gws.volume << "\n";
    for (size_t j = 0; j < wq.size(); ++j) {
      std::cout << "WQ[" << j << "] = " << wq[j] << "  for w = [" << W.col(j).transpose() << "]\n";
    }
    if (W.cols() > 0) std::cout << "M = " << M << "\n";
    if (args.planes) {
      for (int i = 0; i < gws.n_planes(); ++i) {
        std::cout << "plane " << i << ": n = [" << gws.normals.row(i) << "], d = " << gws.offsets(i)
                  << "\n";
      }
    }
  }
  return gws.status ? 0 : 1;
}

}  // namespace

void RegisterGws(CLI::App& root, Registry& registry) {
  auto args = std::make_shared<GwsArgs>();
  CLI::App* sub = root.add_subcommand(
      "gws",
      "Grasp wrench space and task-oriented quality of a contact set.\n"
      "WQ(w) = max{a >= 0 : -a w in GWS} for each external wrench w (the grasp must apply -w);\n"
      "M = min over the wrenches. Without torque_scale or r_max in the contacts file the torque\n"
      "scale is 1 / (largest distance from com to a contact). WQ and M do not depend on it;\n"
      "epsilon, volume and the planes are in scaled coordinates [f; torque_scale * tau].\n"
      "In JSON an unbounded WQ (zero wrench) is null. Exit 1 when the hull cannot be built.");
  sub->add_option("--contacts", args->contacts, "contacts.json")->required();
  sub->add_option("--wrenches", args->wrenches,
                  "wrenches.json: {\"wrenches\": [[fx,fy,fz,tx,ty,tz]]}");
  sub->add_option("--norm", args->norm, "l1 (default) or linf")
      ->check(CLI::IsMember({"l1", "linf"}));
  sub->add_option("--prune", args->prune, "merge scaled wrenches closer than this (default 1e-6)")
      ->check(FiniteIn(0, 1));
  sub->add_option("--merge", args->merge, "qhull facet-merge radius, scaled units (default 0)")
      ->check(FiniteIn(0, 1));
  sub->add_option("--max-primitives", args->max_primitives,
                  "refuse hulls of more primitive wrenches (contacts x cone edges): a grasp has "
                  "under 100; measured on 2 cores, 400 take about 2 s, 1000 about 5 s, 2000 about "
                  "20 s")
      ->capture_default_str()
      ->check(IntegerIn(1, 1000000));
  sub->add_flag("--json", args->json, "print one JSON document on stdout");
  sub->add_flag("--planes", args->planes, "also print the hull planes (n, d) with n.s <= d inside");
  registry.emplace_back(sub, [args] { return Run(*args); });
}

}  // namespace wg::app
