// `wrenchgrasp grasps generate|list|show|evaluate`: the grasp database of paper IV-B.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "app/commands.h"
#include "app/flags.h"
#include "app/progress.h"
#include "core/error.h"
#include "core/scenario.h"
#include "core/statistics.h"
#include "grasp/contacts_json.h"
#include "grasp/grasp_database.h"
#include "grasp/quality.h"
#include "grasp/task_selection.h"
#include "grasp/task_wrenches.h"
#include "render/grasp_quality_plot.h"
#include "sim/grasp_benchmark.h"
#include "sim/grasp_generator.h"

namespace wg::app {
namespace {

using nlohmann::json;

// SIGINT asks the generator to stop after its next commit; a second SIGINT kills as usual.
std::atomic<bool> g_interrupted{false};
extern "C" void OnSigint(int) {
  g_interrupted = true;
  std::signal(SIGINT, SIG_DFL);
}

json Number(double x) { return std::isfinite(x) ? json(x) : json(); }
json Vec(const Eigen::VectorXd& v) {
  json a = json::array();
  for (int i = 0; i < v.size(); ++i) a.push_back(v(i));
  return a;
}

const core::ObjectSpec& PickObject(const core::Scenario& s, const std::string& name) {
  std::string want = name;
  if (want.empty()) want = s.task ? s.task->object : (s.objects.empty() ? "" : s.objects[0].name);
  const core::ObjectSpec* o = s.FindObject(want);
  if (!o)
    throw core::InputError(s.file, "--object", "the scenario has no object named '" + want + "'");
  return *o;
}

// ---------------------------------------------------------------------------------- generate
struct GenerateArgs {
  std::string scenario, object, db;
  int jobs = 1;
  int limit = -1;
  int batch = 32;
  sim::GeneratorParams params;
  bool no_symmetry = false;
  bool json = false;
};

int RunGenerate(GenerateArgs a) {
  a.params.cuboid_rotations = !a.no_symmetry;
  const core::Scenario scenario = core::LoadScenario(a.scenario);
  const core::ObjectSpec& object = PickObject(scenario, a.object);
  a.params.Validate("grasps generate");
  grasp::GraspDatabase db(a.db, grasp::OpenMode::kCreate);
  sim::GenerateOptions options;
  options.jobs = a.jobs;
  options.batch = a.batch;
  options.limit = a.limit;
  auto printer = std::make_shared<ProgressPrinter>();
  options.progress = [printer](const sim::GenerateProgress& p) { (*printer)(p); };
  options.cancel = &g_interrupted;
  g_interrupted = false;
  std::signal(SIGINT, OnSigint);
  const sim::GenerateReport r = sim::GenerateGrasps(db, object, a.params, options);
  std::signal(SIGINT, SIG_DFL);
  const std::optional<grasp::ObjectSummary> s = db.FindObject(object.name);
  const double rate = r.seconds > 0 ? r.simulated / r.seconds : 0;
  if (a.json) {
    json out;
    out["db"] = a.db;
    out["object"] = object.name;
    out["candidates"] = r.total;
    out["resumed"] = r.resumed;
    out["simulated"] = r.simulated - r.stats.rotated;
    out["rotated"] = r.stats.rotated;
    out["grasps_this_run"] = r.grasps;
    out["grasps"] = s ? s->grasps : 0;
    out["force_closure"] = s ? s->force_closure : 0;
    json reasons;
    for (int k = 0; k < grasp::kNumCandidateOutcomes; ++k)
      reasons[grasp::CandidateOutcomeName(grasp::CandidateOutcome(k))] =
          s ? s->outcome_counts[k] : 0;
    out["outcomes"] = reasons;
    out["seconds"] = r.seconds;
    out["candidates_per_second"] = rate;
    out["steps"] = r.steps;
    out["complete"] = r.complete;
    out["interrupted"] = r.cancelled;
    out["db_bytes"] = db.FileBytes();
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << object.name << ": " << r.total << " candidates, " << r.resumed << " done before, "
              << r.simulated << " done in " << r.seconds << " s (" << r.simulated - r.stats.rotated
              << " simulated, " << r.stats.rotated << " rotated from another's closing; " << rate
              << " /s with " << a.jobs << " jobs)\n";
    if (s) {
      std::cout << "stored grasps: " << s->grasps << ", force closure: " << s->force_closure;
      for (int k = 1; k < grasp::kNumCandidateOutcomes; ++k)
        std::cout << ", " << grasp::CandidateOutcomeName(grasp::CandidateOutcome(k)) << ": "
                  << s->outcome_counts[k];
      std::cout << "\n";
    }
  }
  if (r.cancelled) {
    spdlog::warn("interrupted: {} of {} candidates done; run the same command again to resume",
                 r.resumed + r.simulated, r.total);
    return 1;
  }
  return r.complete ? 0 : 1;
}

// ---------------------------------------------------------------------------------- list
struct ListArgs {
  std::string db;
  bool json = false;
};

int RunList(const ListArgs& a) {
  grasp::GraspDatabase db(a.db, grasp::OpenMode::kReadOnly);
  const auto objects = db.ListObjects();
  if (a.json) {
    json out = json::array();
    for (const auto& o : objects) {
      json j;
      j["object"] = o.key.name;
      j["size"] = Vec(o.key.size);
      j["friction"] = o.key.friction;
      j["mass"] = o.key.mass;
      j["candidates"] = o.key.n_candidates;
      j["candidates_done"] = o.candidates_done;
      j["complete"] = o.complete;
      j["grasps"] = o.grasps;
      j["force_closure"] = o.force_closure;
      json reasons;
      for (int k = 0; k < grasp::kNumCandidateOutcomes; ++k)
        reasons[grasp::CandidateOutcomeName(grasp::CandidateOutcome(k))] = o.outcome_counts[k];
      j["outcomes"] = reasons;
      j["hand_hash"] = o.key.hand_hash;
      j["params"] = json::parse(o.key.params_json);
      out.push_back(j);
    }
    std::cout << json{{"db", a.db}, {"objects", out}}.dump(2) << "\n";
    return 0;
  }
  if (objects.empty()) std::cout << a.db << ": no objects\n";
  for (const auto& o : objects) {
    const double share = o.grasps > 0 ? 100.0 * o.force_closure / o.grasps : 0;
    std::cout << o.key.name << "  size " << o.key.size.transpose() << "  " << o.candidates_done
              << "/" << o.key.n_candidates << " candidates" << (o.complete ? "" : " (incomplete)")
              << ", " << o.grasps << " grasps, " << o.force_closure << " force closure (" << share
              << " %)\n";
  }
  return 0;
}

// ---------------------------------------------------------------------------------- show
struct ShowArgs {
  std::string db;
  int64_t id = 0;
  bool json = false;
};

// The whole grasp; its top level is also a contacts.json document, so `wrenchgrasp gws
// --contacts` reads this output as it is and recomputes the same GWS.
json GraspJson(const grasp::GraspRecord& g) {
  json doc = grasp::ContactsToJson(g.contacts);
  for (size_t i = 0; i < g.contacts.contacts.size(); ++i) {
    if (i < g.parts.size()) doc["contacts"][i]["part"] = g.parts[i];
    if (i < g.normal_forces.size()) doc["contacts"][i]["normal_force"] = g.normal_forces[i];
  }
  doc["id"] = g.id;
  doc["object"] = g.object;
  doc["candidate"] = {{"index", g.candidate.index},
                      {"face", grasp::FaceName(g.candidate.face)},
                      {"u", g.candidate.u},
                      {"v", g.candidate.v},
                      {"roll_deg", g.candidate.roll * 180 / M_PI},
                      {"preshape", g.candidate.preshape},
                      {"standoff", g.candidate.standoff}};
  doc["X_OE"] = Vec(core::Vector7FromPose(g.X_OE));
  doc["q_pre"] = Vec(g.q_pre);
  doc["q_gr"] = Vec(g.q_gr);
  doc["q_gr_distal"] = Vec(g.q_gr_distal);
  doc["force_closure"] = g.gws.force_closure;
  doc["epsilon"] = g.gws.epsilon;
  doc["volume"] = g.gws.volume;
  doc["n_planes"] = g.gws.n_planes();
  doc["rank"] = g.gws.rank;
  doc["gws_torque_scale"] = g.gws.torque_scale;
  return doc;
}

int RunShow(const ShowArgs& a) {
  grasp::GraspDatabase db(a.db, grasp::OpenMode::kReadOnly);
  const std::optional<grasp::GraspRecord> g = db.LoadGrasp(a.id);
  if (!g) throw core::InputError(a.db, "--id", "no grasp with id " + std::to_string(a.id));
  if (a.json) {
    std::cout << GraspJson(*g).dump(2) << "\n";
    return 0;
  }
  std::cout << "grasp " << g->id << " of " << g->object << ": candidate " << g->candidate.index
            << " (face " << grasp::FaceName(g->candidate.face) << ", u " << g->candidate.u << ", v "
            << g->candidate.v << ", roll " << g->candidate.roll * 180 / M_PI << " deg, preshape "
            << g->candidate.preshape << ", standoff " << g->candidate.standoff << " m)\n"
            << "X_OE [x y z qw qx qy qz]: " << core::Vector7FromPose(g->X_OE).transpose() << "\n"
            << "q_pre: " << g->q_pre.transpose() << "\nq_gr: " << g->q_gr.transpose()
            << "  distal: " << g->q_gr_distal.transpose() << "\n"
            << "force closure: " << (g->gws.force_closure ? "yes" : "no") << ", epsilon "
            << g->gws.epsilon << ", volume " << g->gws.volume << ", " << g->gws.n_planes()
            << " planes\ncontacts (mu " << g->contacts.params.mu << ", "
            << g->contacts.params.cone_edges << " cone edges):\n";
  for (size_t i = 0; i < g->contacts.contacts.size(); ++i) {
    const auto& c = g->contacts.contacts[i];
    std::cout << "  " << (i < g->parts.size() ? g->parts[i] : "?") << "  p " << c.p.transpose()
              << "  n " << c.n.transpose() << "  force "
              << (i < g->normal_forces.size() ? g->normal_forces[i] : 0) << " N\n";
  }
  return 0;
}

// ---------------------------------------------------------------------------------- evaluate
struct EvaluateArgs {
  std::string db, scenario, plot;
  bool json = false;
  int top = 20;
  int width = 800, height = 600;
};
void WritePlot(const core::ObjectSpec& object, const std::vector<grasp::GraspRecord>& grasps,
               const std::vector<double>& M, double m_best, const EvaluateArgs& a) {
  std::vector<Eigen::Vector3d> p_OE;
  for (const auto& g : grasps) p_OE.push_back(g.X_OE.translation());
  render::WriteGraspQualityPlot(object, p_OE, M, m_best, a.width, a.height, a.plot);
}

int RunEvaluate(const EvaluateArgs& a) {
  const core::Scenario scenario = core::LoadScenario(a.scenario);
  if (!scenario.task) throw core::InputError(scenario.file, "task", "the scenario has no task");
  const core::ObjectSpec& object = PickObject(scenario, scenario.task->object);
  grasp::GraspDatabase db(a.db, grasp::OpenMode::kReadOnly);
  db.RequireObject(object.name, object.size, object.friction);
  const std::vector<grasp::GraspRecord> grasps = db.LoadGrasps(object.name);
  const grasp::WrenchMatrix W =
      grasp::ScenarioTaskWrenches(*scenario.task, object.mass, object.X_WO);
  // the database's view: no workcell, so every grasp takes part
  const grasp::TaskSelection sel = grasp::SelectForTask(grasps, W, scenario.planner.gamma, {});
  const std::vector<double>& M = sel.M;
  std::vector<int> order(grasps.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return M[x] > M[y]; });
  std::vector<bool> selected(grasps.size(), false);
  for (int i : sel.G_best) selected[i] = true;
  if (!a.plot.empty()) WritePlot(object, grasps, M, sel.M_best, a);
  if (a.json) {
    json out;
    out["db"] = a.db;
    out["scenario"] = scenario.name;
    out["object"] = object.name;
    out["gamma"] = scenario.planner.gamma;
    out["n_wrenches"] = W.cols();
    json wj = json::array();
    for (int j = 0; j < W.cols(); ++j) wj.push_back(Vec(W.col(j)));
    out["wrenches"] = wj;
    out["m_best"] = Number(sel.M_best);
    out["status"] = sel.status.ok ? "ok" : sel.status.reason;
    json best = json::array();
    for (int i : sel.G_best) best.push_back(grasps[i].id);
    out["g_best"] = best;
    json rows = json::array();
    for (int i : order) {
      const auto& g = grasps[i];
      rows.push_back({{"id", g.id},
                      {"M", Number(M[i])},
                      {"selected", bool(selected[i])},
                      {"force_closure", g.gws.force_closure},
                      {"epsilon", g.gws.epsilon},
                      {"volume", g.gws.volume},
                      {"face", grasp::FaceName(g.candidate.face)},
                      {"p_OE", Vec(g.X_OE.translation())}});
    }
    out["grasps"] = rows;
    if (!a.plot.empty()) out["plot"] = a.plot;
    std::cout << out.dump(2) << "\n";
  } else {
    std::cout << object.name << ": " << grasps.size() << " grasps, " << W.cols()
              << " task wrenches, M_best " << sel.M_best << ", |G_best| (gamma "
              << scenario.planner.gamma << ") = " << sel.G_best.size() << "\n";
    if (!sel.status) std::cout << sel.status.reason << "\n";
    const int n = std::min<int>(a.top, static_cast<int>(order.size()));
    for (int k = 0; k < n; ++k) {
      const auto& g = grasps[order[k]];
      std::cout << (selected[order[k]] ? "* " : "  ") << "id " << g.id << "  M " << M[order[k]]
                << "  fc " << g.gws.force_closure << "  eps " << g.gws.epsilon << "  face "
                << grasp::FaceName(g.candidate.face) << "  p_OE "
                << g.X_OE.translation().transpose() << "\n";
    }
    if (!a.plot.empty()) std::cout << "wrote " << a.plot << "\n";
  }
  return sel.status ? 0 : 1;
}

}  // namespace

namespace {

// ---------------------------------------------------------------------------------- benchmark
struct BenchmarkArgs {
  std::string db, scenario;
  int samples = 40;
  bool json = false;
};

int RunBenchmark(const BenchmarkArgs& a) {
  const core::Scenario scenario = core::LoadScenario(a.scenario);
  if (!scenario.task) throw core::InputError(scenario.file, "task", "the scenario has no task");
  const core::ObjectSpec& object = PickObject(scenario, scenario.task->object);
  grasp::GraspDatabase db(a.db, grasp::OpenMode::kReadOnly);
  db.RequireObject(object.name, object.size, object.friction);
  const std::vector<grasp::GraspRecord> grasps = db.LoadGrasps(object.name);
  const grasp::WrenchMatrix W =
      grasp::ScenarioTaskWrenches(*scenario.task, object.mass, object.X_WO);
  // the grasps ranked by M; samples evenly spaced over the ranking
  const std::vector<double> M = grasp::SelectForTask(grasps, W, scenario.planner.gamma, {}).M;
  std::vector<int> order(grasps.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = int(i);
  std::stable_sort(order.begin(), order.end(), [&](int x, int y) { return M[x] > M[y]; });
  const int n = std::min<int>(a.samples, int(order.size()));
  sim::HandSimulation hs(object, true);
  std::vector<sim::GraspTrial> trials;
  std::vector<int> picked;
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < n; ++k) {
    const int i = order[size_t(std::llround(double(k) * (order.size() - 1) / std::max(1, n - 1)))];
    // pull along the task wrench that limits this grasp (the argmin of M), i.e. its worst load
    int worst = 0;
    double worst_wq = 1e300;
    for (int j = 0; j < W.cols(); ++j) {
      const double wq = grasp::WrenchQuality(grasps[i].gws, W.col(j));
      if (wq < worst_wq) worst_wq = wq, worst = j;
    }
    const Eigen::Vector3d f = W.col(worst).head<3>();
    if (f.norm() < 1e-9) continue;  // a pure torque: no force to pull with
    trials.push_back(sim::RunGraspTrial(hs, grasps[i], -f.normalized()));
    picked.push_back(i);
    if (isatty(STDERR_FILENO)) std::fprintf(stderr, "\rgrasp benchmark: %d/%d", k + 1, n);
  }
  if (isatty(STDERR_FILENO)) std::fputs("\n", stderr);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  // the measured breakaway force against M and against the GWS's prediction
  std::vector<double> m_valid, pred_valid, slip_valid, ratio;
  for (size_t k = 0; k < trials.size(); ++k) {
    if (!trials[k].valid) continue;
    m_valid.push_back(M[picked[k]]);
    pred_valid.push_back(trials[k].predicted_force);
    slip_valid.push_back(trials[k].slip_force);
    if (!trials[k].held_to_max && trials[k].predicted_force > 0.1)
      ratio.push_back(trials[k].slip_force / trials[k].predicted_force);
  }
  const double median_ratio = core::UpperMedian(ratio);
  const double rho_m = core::SpearmanCorrelation(m_valid, slip_valid),
               rho_pred = core::SpearmanCorrelation(pred_valid, slip_valid);
  json out;
  out["db"] = a.db;
  out["scenario"] = scenario.name;
  out["trials"] = trials.size();
  out["valid"] = m_valid.size();
  out["spearman_M_vs_slip_force"] = rho_m;
  out["spearman_predicted_vs_slip_force"] = rho_pred;
  out["median_slip_over_predicted"] = median_ratio;
  out["seconds"] = seconds;
  json rows = json::array();
  for (size_t k = 0; k < trials.size(); ++k) {
    const auto& t = trials[k];
    rows.push_back({{"id", t.grasp_id},
                    {"M", Number(M[picked[k]])},
                    {"valid", t.valid},
                    {"normal_force", t.normal_force},
                    {"wq_unit", Number(t.wq_unit)},
                    {"predicted_force", Number(t.predicted_force)},
                    {"slip_force", t.slip_force},
                    {"held_to_max", t.held_to_max},
                    {"reason", t.reason}});
  }
  out["grasps"] = rows;
  if (a.json) {
    std::cout << out.dump(2) << std::endl;
    return 0;
  }
  std::printf("%6s %9s %8s %9s %9s %9s\n", "id", "M", "N [N]", "pred [N]", "slip [N]", "");
  for (size_t k = 0; k < trials.size(); ++k) {
    const auto& t = trials[k];
    std::printf("%6lld %9.4f %8.2f %9.2f %9.2f %s\n", (long long)t.grasp_id, M[picked[k]],
                t.normal_force, t.predicted_force, t.slip_force,
                t.valid ? (t.held_to_max ? "held to the maximum" : "") : t.reason.c_str());
  }
  std::printf(
      "%zu trials (%zu valid) in %.1f s: Spearman(M, slip force) = %.3f, Spearman(predicted, slip) "
      "= %.3f, "
      "median slip / predicted = %.2f\n",
      trials.size(), m_valid.size(), seconds, rho_m, rho_pred, median_ratio);
  return 0;
}

}  // namespace

void RegisterGrasps(CLI::App& root, Registry& registry) {
  CLI::App* grasps = root.add_subcommand(
      "grasps", "The grasp database: generation by simulated finger closing, listing, evaluation.");
  grasps->require_subcommand(1);

  auto g = std::make_shared<GenerateArgs>();
  CLI::App* gen = grasps->add_subcommand(
      "generate",
      "Simulate closing the hand at candidate poses around a scenario object (hand and object "
      "only)\n"
      "and store the grasps. Resumes an interrupted run; refuses a database made for another "
      "object,\n"
      "hand or parameters (exit 2). Ctrl-C stops after the next commit (exit 1, rerun to resume).");
  gen->add_option("--scenario", g->scenario, "Scenario file (YAML)")->required();
  gen->add_option("--object", g->object, "Object name (default: the task's object)");
  gen->add_option("--db", g->db, "Grasp database (SQLite), created when missing")->required();
  gen->add_option("--jobs", g->jobs, "Worker threads (default 1); the result does not depend on it")
      ->check(IntegerIn(1, kMaxJobs));
  gen->add_option("--spacing", g->params.spacing,
                  "Approach ray grid spacing on each face [m] (0.03)")
      ->check(FiniteAbove(0, 1));
  gen->add_option("--rolls", g->params.rolls_deg,
                  "Roll angles about the approach [deg] (0 45 90 135)")
      ->check(FiniteIn(-360, 360));
  gen->add_option("--standoffs", g->params.standoffs, "Standoffs [m] (0.04 0.06)")
      ->check(FiniteIn(0, 0.2));
  gen->add_option("--close-velocity", g->params.close_velocity,
                  "Finger closing velocity [rad/s] (2)")
      ->check(FiniteAbove(0, 100));
  gen->add_option("--close-current", g->params.close_current, "Finger current limit [A] (1.5)")
      ->check(FiniteAbove(0, 100));
  gen->add_option("--limit", g->limit, "Simulate at most this many candidates in this run")
      ->check(IntegerIn(0, kMaxCount));
  gen->add_option("--batch", g->batch, "Candidates per transaction (32)")
      ->check(IntegerIn(1, 100000));
  gen->add_flag("--no-symmetry", g->no_symmetry,
                "Simulate every candidate, instead of one per orbit of the box's rotations onto "
                "itself\n(the others' grasps rotated from its closing; see src/grasp/README.md). A "
                "set made\nwith it is another set: its key differs");
  gen->add_flag("--json", g->json, "Print a JSON summary on stdout");
  registry.emplace_back(gen, [g] { return RunGenerate(*g); });

  auto l = std::make_shared<ListArgs>();
  CLI::App* list =
      grasps->add_subcommand("list", "One line per object: counts, force-closure share.");
  list->add_option("--db", l->db, "Grasp database")->required();
  list->add_flag("--json", l->json, "Print one JSON document");
  registry.emplace_back(list, [l] { return RunList(*l); });

  auto s = std::make_shared<ShowArgs>();
  CLI::App* show = grasps->add_subcommand(
      "show", "One grasp. With --json the document is also a contacts.json for `wrenchgrasp gws`.");
  show->add_option("--db", s->db, "Grasp database")->required();
  show->add_option("--id", s->id, "Grasp id (see evaluate/list)")
      ->required()
      ->check(IntegerIn(0, std::numeric_limits<int64_t>::max()));
  show->add_flag("--json", s->json, "Print one JSON document");
  registry.emplace_back(show, [s] { return RunShow(*s); });

  auto e = std::make_shared<EvaluateArgs>();
  CLI::App* eval = grasps->add_subcommand(
      "evaluate",
      "M = min over the scenario's task wrenches (gravity at each pose of T, user wrenches) of WQ\n"
      "for each grasp, sorted, and G_best = {M >= gamma M_best}. --plot renders the paper's Fig. "
      "5:\n"
      "one sphere per grasp at the hand position, size and colour by M / M_best.");
  eval->add_option("--db", e->db, "Grasp database")->required();
  eval->add_option("--scenario", e->scenario, "Scenario file with a task")->required();
  eval->add_option("--plot", e->plot, "Write the quality plot (PNG)")->check(OutputFile({".png"}));
  eval->add_option("--top", e->top, "Rows printed in text mode (20)")
      ->check(IntegerIn(0, kMaxCount));
  eval->add_flag("--json", e->json, "Print one JSON document");
  registry.emplace_back(eval, [e] { return RunEvaluate(*e); });

  auto b = std::make_shared<BenchmarkArgs>();
  CLI::App* bench = grasps->add_subcommand(
      "benchmark",
      "Physics-based grasp success: for grasps sampled evenly over the ranking by M, the hand "
      "closes on\n"
      "the free object (hand-only model, no gravity) and a force along the grasp's worst task "
      "wrench\n"
      "rises at 10 N/s until the object slips in the hand. Reports the slip force against M and\n"
      "against the GWS's prediction WQ(unit force) x total normal force (rank correlations).");
  bench->add_option("--db", b->db, "Grasp database")->required();
  bench->add_option("--scenario", b->scenario, "Scenario file with a task")->required();
  bench->add_option("--samples", b->samples, "Grasps to try")
      ->capture_default_str()
      ->check(IntegerIn(3, 100000));
  bench->add_flag("--json", b->json, "Print one JSON document");
  registry.emplace_back(bench, [b] { return RunBenchmark(*b); });
}

}  // namespace wg::app
